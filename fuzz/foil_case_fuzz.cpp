// libFuzzer target for the [foils] table of the RAO case file (cli/src/foil_case.cpp): element
// arrays, types, ranges, the axes conversion and the physical checks of every element, then the
// foil terms of what passed. Anything but core::InputError is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "foil_case_toml.hpp"
#include "seakeep/core/error.hpp"
#include "seakeep/core/toml_text.hpp"
#include "seakeep/foils/foil_terms.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  toml::table root;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    seakeep::core::check_toml_ascii(text, "fuzz.toml");  // as case_file.cpp does before toml++
    root = toml::parse(text, std::string_view("fuzz.toml"));
  } catch (const toml::parse_error&) {
    return 0;
  } catch (const seakeep::core::InputError&) {
    return 0;
  }
  try {
    const auto f = seakeep::cli::parse_foil_case(root, "fuzz.toml");
    if (!f) return 0;
    const seakeep::foils::FoilSystem s = seakeep::cli::to_ship_axes(*f, 0.0, 0.0);
    seakeep::foils::FoilConditions c;
    c.omega = 1.0;
    for (double speed : {0.0, 2.0}) {
      c.speed = speed;
      (void)seakeep::foils::foil_contributions(s, c, 0.0);
    }
  } catch (const seakeep::core::InputError&) {
  }
  return 0;
}
