// The command line's own mistakes in tierlint's words: a misspelled
// subcommand, and CLI11's parse errors with the `tierlint: error:` prefix and a
// "did you mean" for an unknown option.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace tierlint {

// The error for `tierlint WORD ...` when WORD is a misspelled subcommand of
// `app` (`lnt`, `analyse`): not an existing path, no '/' and no shader
// extension, and near a subcommand's name. Nullopt otherwise (WORD is then a
// path for the default `lint`).
std::optional<std::string> UnknownCommandError(const CLI::App& app, const std::string& word);

// CLI11's failure message (App::failure_message) for tierlint: "tierlint:
// error: " and CLI11's text, a "did you mean --gpu?" for an unknown option near
// one of the subcommand's, and where --help is.
std::string UsageErrorMessage(const CLI::App* app, const CLI::Error& error);

}  // namespace tierlint
