#include "clients/view/CommandRequest.hpp"

#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace thermolio::view {
namespace {

struct AllowedVerb {
  std::string_view verb;
  std::array<std::string_view, 1> arguments;  // "" = none
};
constexpr std::array<AllowedVerb, 5> kVerbs{
    {{"start", {""}}, {"stop", {""}}, {"save", {"name"}}, {"lio-reset", {"why"}}, {"status", {""}}}};
constexpr std::size_t kMaxArgumentBytes = 256;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

CommandParse parse_command_request(std::string_view body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) return {std::nullopt, "the command body is not JSON"};
  if (!j.is_object()) return {std::nullopt, "the command body must be a JSON object"};
  for (const auto& [key, value] : j.items()) {
    if (key != "verb" && key != "arguments")
      return {std::nullopt, "unknown field \"" + key + "\" in the command"};
  }
  const auto verb_it = j.find("verb");
  if (verb_it == j.end() || !verb_it->is_string())
    return {std::nullopt, "the command needs a string \"verb\""};
  const std::string verb = verb_it->get<std::string>();
  const AllowedVerb* allowed = nullptr;
  for (const AllowedVerb& v : kVerbs) {
    if (v.verb == verb) allowed = &v;
  }
  if (!allowed) {
    std::string names;
    for (const AllowedVerb& v : kVerbs) names += (names.empty() ? "" : ", ") + std::string(v.verb);
    return {std::nullopt, "unknown verb \"" + verb.substr(0, 64) + "\" (the viewer sends " + names + ")"};
  }
  CommandRequest request{verb, {}};
  if (const auto args = j.find("arguments"); args != j.end() && !args->is_null()) {
    if (!args->is_object()) return {std::nullopt, "\"arguments\" must be an object"};
    for (const auto& [key, value] : args->items()) {
      bool known = false;
      for (std::string_view a : allowed->arguments) known |= !a.empty() && a == key;
      if (!known) return {std::nullopt, verb + " takes no argument \"" + key.substr(0, 64) + "\""};
      if (!value.is_string()) return {std::nullopt, "argument \"" + key + "\" must be a string"};
      const std::string text = value.get<std::string>();
      if (text.size() > kMaxArgumentBytes)
        return {std::nullopt,
                "argument \"" + key + "\" is longer than " + std::to_string(kMaxArgumentBytes) + " bytes"};
      if (text.empty()) continue;  // an empty field in the page: the rig's default
      request.arguments.emplace_back(key, text);
    }
  }
  return {std::move(request), {}};
}

bool token_matches(std::string_view authorization, std::string_view token) {
  constexpr std::string_view kScheme = "Bearer ";
  if (token.empty() || authorization.size() < kScheme.size() ||
      authorization.substr(0, kScheme.size()) != kScheme)
    return false;
  const std::string_view given = authorization.substr(kScheme.size());
  unsigned difference = given.size() == token.size() ? 0u : 1u;
  for (std::size_t i = 0; i < given.size(); ++i) {
    difference |= static_cast<unsigned char>(given[i]) ^ static_cast<unsigned char>(token[i % token.size()]);
  }
  return difference == 0;
}

std::string read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("operator token file " + path + " cannot be read");
  std::string line;
  std::getline(in, line);
  const std::string_view token = trim(line);
  if (token.empty())
    throw std::runtime_error("operator token file " + path + " holds no token on its first line");
  return std::string(token);
}

}  // namespace thermolio::view
