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

# seakeep_part(<part> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...]): the library of one part,
# target seakeep_<part> with alias seakeep::<part>, public headers in <part>/include, internal
# headers in <part>/src.
function(seakeep_part part)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(seakeep_${part} ${ARG_SOURCES})
  add_library(seakeep::${part} ALIAS seakeep_${part})
  target_include_directories(seakeep_${part} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(seakeep_${part} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  seakeep_target_options(seakeep_${part})
endfunction()
