# Warnings and sanitizer flags shared by every seakeep target.
# seakeep_target_options(<target>) applies them; third-party headers come in as SYSTEM includes.
add_library(seakeep_options INTERFACE)
target_compile_options(seakeep_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)
if(SEAKEEP_SANITIZE)
  target_compile_options(seakeep_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(seakeep_options INTERFACE -fsanitize=address,undefined)
endif()
if(SEAKEEP_FUZZ)
  target_compile_options(seakeep_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
  target_link_options(seakeep_options INTERFACE -fsanitize=address,undefined)
endif()

function(seakeep_target_options target)
  target_link_libraries(${target} PRIVATE seakeep_options)
endfunction()
