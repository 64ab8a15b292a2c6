// The `seakeep kernel tabulate` configuration file (TOML; keys in docs/acv_kernel_table.md).
#pragma once

#include <string>

#include "seakeep/acv_kernel/kernel_table.hpp"

namespace seakeep::acv_kernel {

// Parses and validates a table configuration; core::InputError names file:line and the key.
TableSpec parse_table_config(const std::string& text, const std::string& source);
TableSpec read_table_config(const std::string& path);

}  // namespace seakeep::acv_kernel
