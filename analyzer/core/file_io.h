// Reading whole files: the one way tierlint reads an input, a config, a model,
// a report or an included file into memory.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tierlint {

// The file's bytes; nullopt when it cannot be opened or a read fails.
std::optional<std::string> ReadFile(const std::string& path);

// The file's lines without their '\n' (a '\r' before it is kept); empty when
// the file cannot be read.
std::vector<std::string> ReadLines(const std::string& path);

}  // namespace tierlint
