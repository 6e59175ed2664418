#include "chute_deck.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "locations.hpp"

namespace bagnold::apps {

std::string default_chute_deck(const std::string& engine) {
  return inputs_dir() + (engine == "liggghts" ? "/liggghts/chute.liggghts" : "/lammps/chute.lmp");
}

std::string default_continue_deck() { return inputs_dir() + "/lammps/chute_continue.lmp"; }

std::string default_state_deck() { return inputs_dir() + "/lammps/chute_state.lmp"; }

std::string default_from_state_deck(const std::string& engine) {
  return inputs_dir() + (engine == "liggghts" ? "/liggghts/chute_from_state.liggghts" : "/lammps/chute_from_state.lmp");
}

namespace {

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

// One command: its comment cut (a # outside quotes) and its blanks outside
// quotes made single spaces, trimmed. Quoted text is kept as written.
std::string normalise(const std::string& line) {
  std::string out;
  char quote = 0;
  bool blank = false;
  for (char c : line) {
    if (quote == 0 && c == '#') break;
    if (quote == 0 && (c == ' ' || c == '\t' || c == '\r')) {
      blank = true;
      continue;
    }
    if (blank && !out.empty()) out += ' ';
    blank = false;
    if (c == '"' || c == '\'') quote = quote == 0 ? c : quote == c ? 0 : quote;
    out += c;
  }
  return out;
}

std::vector<std::string> words(const std::string& command) {
  std::vector<std::string> w;
  std::istringstream in(command);
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The names after each occurrence of prefix (v_NAME, c_NAME, ${NAME}).
std::set<std::string> names_after(const std::string& command, const std::string& prefix) {
  std::set<std::string> names;
  for (std::size_t at = command.find(prefix); at != std::string::npos; at = command.find(prefix, at + 1)) {
    if (prefix != "${" && at > 0 && name_char(command[at - 1])) continue;  // x_v_a is not v_a
    std::size_t end = at + prefix.size();
    while (end < command.size() && name_char(command[end])) ++end;
    if (end > at + prefix.size()) names.insert(command.substr(at + prefix.size(), end - at - prefix.size()));
  }
  return names;
}

// The variables a command reads: v_NAME, ${NAME}, $X (one character) and
// the names next advances (a loop's count decides how often its body runs).
std::set<std::string> variables_read(const std::string& command) {
  auto names = names_after(command, "v_");
  const auto w = words(command);
  if (!w.empty() && w[0] == "next") names.insert(w.begin() + 1, w.end());
  for (const auto& n : names_after(command, "${")) names.insert(n);
  for (std::size_t i = 0; i + 1 < command.size(); ++i)
    if (command[i] == '$' && command[i + 1] != '{' && command[i + 1] != '(' && name_char(command[i + 1]))
      names.insert(std::string(1, command[i + 1]));
  return names;
}

// The names after every `variable` in a command (its own definition, or one
// inside an if's quoted command).
std::set<std::string> variables_defined(const std::string& command) {
  std::set<std::string> names;
  const std::string word = "variable";
  for (std::size_t at = command.find(word); at != std::string::npos; at = command.find(word, at + 1)) {
    if (at > 0 && name_char(command[at - 1])) continue;
    std::size_t i = at + word.size();
    if (i >= command.size() || (command[i] != ' ' && command[i] != '\t')) continue;
    while (i < command.size() && (command[i] == ' ' || command[i] == '\t')) ++i;
    std::size_t end = i;
    while (end < command.size() && name_char(command[end])) ++end;
    if (end > i) names.insert(command.substr(i, end - i));
  }
  return names;
}

// The arguments of a command as LAMMPS splits them: blanks separate, a
// single- or double-quoted argument is one (its quotes removed). False for
// what this does not read as LAMMPS does (triple quotes, an open quote).
bool quoted_words(const std::string& command, std::vector<std::string>& out) {
  if (command.find("\"\"\"") != std::string::npos) return false;
  out.clear();
  std::size_t i = 0;
  while (i < command.size()) {
    if (command[i] == ' ') {
      ++i;
      continue;
    }
    if (command[i] == '"' || command[i] == '\'') {
      const std::size_t end = command.find(command[i], i + 1);
      if (end == std::string::npos) return false;
      out.push_back(command.substr(i + 1, end - i - 1));
      i = end + 1;
    } else {
      const std::size_t end = std::min(command.find(' ', i), command.size());
      out.push_back(command.substr(i, end - i));
      i = end;
    }
  }
  return true;
}

bool output_only_command(const std::string& command);

// if "cond" then "c1" "c2" ... [elif "cond" "c" ...] [else "c" ...] whose
// every command writes output only (evaluating a condition changes nothing).
bool output_only_if(const std::string& command) {
  std::vector<std::string> w;
  if (!quoted_words(command, w) || w.size() < 4 || w[0] != "if" || w[2] != "then") return false;
  for (std::size_t i = 3; i < w.size(); ++i) {
    if (w[i] == "elif") {
      ++i;  // its condition
      continue;
    }
    if (w[i] == "else") continue;
    if (!output_only_command(normalise(w[i]))) return false;
  }
  return true;
}

bool output_only_command(const std::string& command) {
  static const std::set<std::string> output = {"print", "log", "echo", "dump", "undump", "dump_modify",
                                               "write_dump", "thermo", "thermo_style", "thermo_modify"};
  const auto w = words(command);
  if (!w.empty() && w[0] == "if") return output_only_if(command);
  if (w.empty() || !output.count(w[0])) return false;
  if (w[0] == "thermo_modify")
    for (const auto& x : w)
      if (x == "lost" || x == "lost/bond" || x == "temp" || x == "press") return false;
  return true;
}

}  // namespace

std::string deck_fingerprint(const std::string& path) {
  std::string text;
  if (!read_file(path, text)) return "";
  return fmt::format("{:016x}", fnv1a64(text));
}

std::string deck_physics_text(const std::string& deck_text) {
  // Commands, with & continuations joined.
  std::vector<std::string> commands;
  std::istringstream in(deck_text);
  std::string pending;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t last = line.find_last_not_of(" \t");
    if (last != std::string::npos && line[last] == '&') {
      pending += line.substr(0, last) + " ";
      continue;
    }
    const std::string command = normalise(pending + line);
    pending.clear();
    if (!command.empty()) commands.push_back(command);
  }
  if (!pending.empty() && !normalise(pending).empty()) commands.push_back(normalise(pending));

  // Computes of a style that holds no state between invocations.
  static const std::set<std::string> stateless = {"reduce", "reduce/region", "ke", "temp", "pe", "pressure",
                                                  "count/type", "property/atom"};
  std::set<std::string> stateless_computes;
  std::map<std::string, std::vector<std::size_t>> definitions;  // variable -> its definition lines
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const auto w = words(commands[i]);
    if (w.size() >= 4 && w[0] == "compute" && stateless.count(w[3])) stateless_computes.insert(w[1]);
    if (w.size() >= 2 && w[0] == "variable") definitions[w[1]].push_back(i);
  }
  auto names_a_counting_compute = [&](const std::string& command) {
    for (const auto& c : names_after(command, "c_"))
      if (!stateless_computes.count(c)) return true;
    return false;
  };

  // Variables whose evaluation invokes a counting compute, directly or
  // through another such variable (to a fixed point); a definition inside an
  // if's quoted command counts with its whole line.
  std::set<std::string> counting_variables;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& command : commands) {
      bool counts = names_a_counting_compute(command);
      for (const auto& v : variables_read(command)) counts = counts || counting_variables.count(v) > 0;
      if (!counts) continue;
      for (const auto& name : variables_defined(command))
        if (counting_variables.insert(name).second) changed = true;
    }
  }
  auto invokes_a_counter = [&](const std::string& command) {
    if (names_a_counting_compute(command)) return true;
    for (const auto& v : variables_read(command))
      if (counting_variables.count(v)) return true;
    return false;
  };

  std::vector<bool> out(commands.size(), false);
  for (std::size_t i = 0; i < commands.size(); ++i) out[i] = output_only_command(commands[i]);
  // A variable read only by lines left out is left out too, to a fixed point.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [name, lines] : definitions) {
      if (out[lines.front()]) continue;
      bool read_by_kept = false;
      for (std::size_t i = 0; i < commands.size() && !read_by_kept; ++i) {
        const bool defines = std::find(lines.begin(), lines.end(), i) != lines.end();
        if (!out[i] && !defines && variables_read(commands[i]).count(name)) read_by_kept = true;
      }
      if (read_by_kept) continue;
      bool read_at_all = false;  // a variable nothing reads may be one bagnold chute sets: it stays
      for (std::size_t i = 0; i < commands.size() && !read_at_all; ++i)
        if (std::find(lines.begin(), lines.end(), i) == lines.end() && variables_read(commands[i]).count(name))
          read_at_all = true;
      if (!read_at_all) continue;
      for (std::size_t i : lines) out[i] = true;
      changed = true;
    }
  }
  // How often output is written decides how often it invokes what it names:
  // if any of it invokes a counting compute, no output line is left out.
  bool output_safe = true;
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (out[i] && invokes_a_counter(commands[i])) output_safe = false;
  std::string text;
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (!out[i] || !output_safe) text += commands[i] + "\n";
  return text;
}

std::string deck_physics_fingerprint(const std::string& path) {
  std::string text;
  if (!read_file(path, text)) return "";
  return fmt::format("physics1:{:016x}", fnv1a64(deck_physics_text(text)));
}

}  // namespace bagnold::apps
