// load_mdp: MDPs from a text or JSON file, with errors that name the line or the field.
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "tabular/mdp.hpp"

namespace rl {
namespace {

Mdp sized_mdp(const std::filesystem::path& path, int states, int actions) {
  Mdp m;
  m.name = path.stem().string();
  m.n_states = states;
  m.n_actions = actions;
  m.outcomes.resize(states * actions);
  m.terminal.assign(states, false);
  for (int a = 0; a < actions; ++a) m.action_names.push_back(std::to_string(a));
  return m;
}

// Text format, one statement per line, '#' starts a comment:
//   states N
//   actions M
//   terminal s1 s2 ...          (optional, informational)
//   s a next prob reward        (one line per outcome)
Mdp load_text(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  const std::string file = path.string();
  long states = -1, actions = -1;
  Mdp m;
  bool sized = false;
  std::vector<long> terminal;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto where = [&] { return fmt::format("{}:{}", file, line_no); };
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    std::string rest;
    if (first == "states" || first == "actions") {
      long n = 0;
      if (!(words >> n) || n <= 0 || (words >> rest))
        throw UsageError(fmt::format("{}: expected '{} N' with N a positive whole number", where(), first));
      const long limit = first == "states" ? kMaxStates : kMaxActions;
      if (n > limit) throw UsageError(fmt::format("{}: {} {} is more than the {} allowed", where(), first, n, limit));
      if (sized) throw UsageError(fmt::format("{}: '{}' must come before the transitions", where(), first));
      (first == "states" ? states : actions) = n;
      continue;
    }
    if (first == "terminal") {
      for (long s = 0; words >> s;) terminal.push_back(s);
      if (!words.eof()) throw UsageError(fmt::format("{}: expected 'terminal s1 s2 ...' with state numbers", where()));
      continue;
    }
    if (!sized) {
      if (states <= 0 || actions <= 0)
        throw UsageError(fmt::format("{}: give 'states N' and 'actions M' before the first transition", where()));
      m = sized_mdp(path, static_cast<int>(states), static_cast<int>(actions));
      sized = true;
    }
    std::istringstream row(line);
    long s = 0, a = 0, next = 0;
    double prob = 0, reward = 0;
    if (!(row >> s >> a >> next >> prob >> reward) || (row >> rest))
      throw UsageError(fmt::format("{}: expected 's a next prob reward' (5 numbers)", where()));
    if (s < 0 || s >= states) throw UsageError(fmt::format("{}: state {} is not in 0..{}", where(), s, states - 1));
    if (a < 0 || a >= actions) throw UsageError(fmt::format("{}: action {} is not in 0..{}", where(), a, actions - 1));
    if (next < 0 || next >= states)
      throw UsageError(fmt::format("{}: next state {} is not in 0..{}", where(), next, states - 1));
    if (!(prob >= 0 && prob <= 1)) throw UsageError(fmt::format("{}: probability {} is not in [0, 1]", where(), prob));
    m.outcomes[s * actions + a].push_back({static_cast<int>(next), prob, reward});
  }
  if (!sized) throw UsageError(file + ": no transitions (see common/README.md for the format)");
  for (long s : terminal) {
    if (s < 0 || s >= states)
      throw UsageError(fmt::format("{}: terminal state {} is not in 0..{}", file, s, states - 1));
    m.terminal[s] = true;
  }
  m.validate(file);
  return m;
}

// JSON format:
//   {"states": 2, "actions": 2, "terminal": [1],
//    "transitions": [{"state": 0, "action": 0, "next": 1, "prob": 1.0, "reward": 0.5}, ...]}
Mdp load_json(const std::filesystem::path& path) {
  const std::string file = path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw UsageError(fmt::format("{}: not valid JSON (byte {})", file, e.byte));
  } catch (const nlohmann::json::out_of_range&) {  // a number too large for a double, such as 1e999
    throw UsageError(fmt::format("{}: not valid JSON (a number out of range)", file));
  }
  if (!j.is_object()) throw UsageError(file + ": the top level must be an object");
  auto integer = [&](const nlohmann::json& obj, const char* key, const std::string& field) {
    if (!obj.contains(key)) throw UsageError(fmt::format("{}: {}: missing", file, field));
    const auto& v = obj.at(key);
    if (!v.is_number_integer()) throw UsageError(fmt::format("{}: {}: must be a whole number", file, field));
    return v.get<long>();
  };
  auto number = [&](const nlohmann::json& obj, const char* key, const std::string& field) {
    if (!obj.contains(key)) throw UsageError(fmt::format("{}: {}: missing", file, field));
    const auto& v = obj.at(key);
    if (!v.is_number()) throw UsageError(fmt::format("{}: {}: must be a number", file, field));
    return v.get<double>();
  };
  const long states = integer(j, "states", "states");
  const long actions = integer(j, "actions", "actions");
  if (states <= 0 || states > kMaxStates)
    throw UsageError(fmt::format("{}: states: must be in 1..{}", file, kMaxStates));
  if (actions <= 0 || actions > kMaxActions)
    throw UsageError(fmt::format("{}: actions: must be in 1..{}", file, kMaxActions));
  Mdp m = sized_mdp(path, static_cast<int>(states), static_cast<int>(actions));
  if (j.contains("name") && j["name"].is_string()) m.name = j["name"].get<std::string>();
  if (!j.contains("transitions") || !j["transitions"].is_array())
    throw UsageError(file + ": transitions: missing, or not an array");
  const auto& list = j["transitions"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("transitions[{}]", i);
    const auto& t = list[i];
    if (!t.is_object()) throw UsageError(fmt::format("{}: {}: must be an object", file, field));
    const long s = integer(t, "state", field + ".state");
    const long a = integer(t, "action", field + ".action");
    const long next = integer(t, "next", field + ".next");
    const double prob = number(t, "prob", field + ".prob");
    const double reward = number(t, "reward", field + ".reward");
    if (s < 0 || s >= states)
      throw UsageError(fmt::format("{}: {}.state: {} is not in 0..{}", file, field, s, states - 1));
    if (a < 0 || a >= actions)
      throw UsageError(fmt::format("{}: {}.action: {} is not in 0..{}", file, field, a, actions - 1));
    if (next < 0 || next >= states)
      throw UsageError(fmt::format("{}: {}.next: {} is not in 0..{}", file, field, next, states - 1));
    if (!(prob >= 0 && prob <= 1)) throw UsageError(fmt::format("{}: {}.prob: {} is not in [0, 1]", file, field, prob));
    m.outcomes[s * actions + a].push_back({static_cast<int>(next), prob, reward});
  }
  if (j.contains("terminal")) {
    const auto& term = j["terminal"];
    if (!term.is_array()) throw UsageError(file + ": terminal: must be an array of states");
    for (std::size_t i = 0; i < term.size(); ++i) {
      if (!term[i].is_number_integer() || term[i].get<long>() < 0 || term[i].get<long>() >= states)
        throw UsageError(fmt::format("{}: terminal[{}]: must be a state in 0..{}", file, i, states - 1));
      m.terminal[term[i].get<std::size_t>()] = true;
    }
  }
  m.validate(file);
  return m;
}

}  // namespace

Mdp load_mdp(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw UsageError("--mdp-file: " + path.string() + " is not a file");
  return path.extension() == ".json" ? load_json(path) : load_text(path);
}

}  // namespace rl
