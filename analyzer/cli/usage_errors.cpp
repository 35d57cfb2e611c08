#include "cli/usage_errors.h"

#include <cctype>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/nearest_name.h"
#include "frontend/shader_source.h"

namespace tierlint {
namespace {

// The option names a user could have meant: the chosen subcommand's (else the
// top level's), spelled as typed ("--gpu", "-j").
std::vector<std::string> OptionSpellings(const CLI::App* app) {
  const std::vector<CLI::App*> chosen = app->get_subcommands();
  const CLI::App* scope = chosen.empty() ? app : chosen.back();
  std::vector<std::string> names;
  for (const CLI::Option* option : scope->get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

// ", did you mean --gpu?" for the unknown options in an ExtrasError's list.
std::string OptionSuggestions(const CLI::App* app, const std::string& message) {
  const size_t colon = message.find(": ");
  if (colon == std::string::npos) return "";
  const std::vector<std::string> known = OptionSpellings(app);
  std::istringstream extras(message.substr(colon + 2));
  std::string word, suggestions;
  while (extras >> word) {
    if (word.size() < 2 || word[0] != '-') continue;
    const std::string nearest = NearestName(word.substr(0, word.find('=')), known);
    if (!nearest.empty()) suggestions += (suggestions.empty() ? "" : ", ") + nearest;
  }
  return suggestions.empty() ? "" : " (did you mean " + suggestions + "?)";
}

}  // namespace

std::optional<std::string> UnknownCommandError(const CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-' || word.find('/') != std::string::npos || IsShaderPath(word))
    return std::nullopt;
  std::error_code ec;
  if (std::filesystem::exists(word, ec) || ec) return std::nullopt;
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
  const std::string nearest = NearestName(word, commands);
  if (nearest.empty()) return std::nullopt;
  return "tierlint: error: unknown command '" + word + "' (did you mean " + nearest + "?)";
}

std::string UsageErrorMessage(const CLI::App* app, const CLI::Error& error) {
  std::string message = error.what();
  // CLI11 writes sentences ("The following argument was not expected"); a
  // diagnostic here starts lower-case, as a compiler's do.
  if (!message.empty() && message[0] != '-')
    message[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(message[0])));
  // By type: CLI11 gives a subcommand's ExtrasError the subcommand's name.
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr)
    message += OptionSuggestions(app, message);
  const std::vector<CLI::App*> chosen = app->get_subcommands();
  const std::string help =
      chosen.empty() ? "tierlint --help" : "tierlint " + chosen.back()->get_name() + " --help";
  return "tierlint: error: " + message + "\ntierlint: note: `" + help + "` lists the options\n";
}

}  // namespace tierlint
