// check_references: the repository's references to itself resolve, in a git checkout.
//   check_references ROOT
// The files are those `git ls-files` lists (a fresh clone has nothing else); a checker run outside
// a git checkout (no ROOT/.git) says so and exits 0. One line per problem, FILE:LINE: what is wrong;
// exit 1 if any. Seven checks:
//  links    every relative Markdown link or image, [text](path), [text](path#anchor), (#anchor) and
//           [label]: path, in a tracked .md file names a tracked file or folder, and its anchor is a
//           heading of the target .md file (GitHub's slug: lowercase, punctuation but '-' and '_'
//           dropped, spaces to '-', repeats get -1, -2, ...) or an <a id="X"> / <a name="X"> there.
//           Links with a scheme (http:, https:, mailto:, ...) are not checked, nor the anchors of
//           links to files that are not Markdown (#L10 of a source file).
//  paths    every whitespace-separated word of an inline code span (`...`) in a tracked .md file
//           that starts with a tracked top-level folder and a slash (`common/nn/linear.hpp`,
//           `bash scripts/ch09_results.sh`: its second word) is a tracked file or folder (a trailing
//           slash: a folder). A :LINE or #anchor suffix, surrounding quotes or parentheses and a
//           VAR= prefix are dropped first. Not checked: placeholders and globs (a word with * ? $ < >
//           { } [ ], NN, N.k or ...), paths git ignores (build/, runs/: .gitignore) and fenced code.
//  outside  no tracked text file names the folder `shared` + '/', which is not in the repository.
//  control  no tracked .md or C++ file holds a control character but newline and carriage return,
//           not even a tab (a tab, backspace or form feed is what "\t", "\b" or "\f" of "\theta",
//           "\bar" or "\frac" becomes in an unescaped string of the script that wrote the text);
//           tests/ is not checked, its inputs may be bad on purpose.
//  width    no line of a tracked C++ file is longer than 120 characters (.clang-format's limit);
//           exercises/ is not checked: exgen writes it.
//  functions a backticked call with empty parentheses (`name()`, `ns::Class::name()`) names a function
//           that the tracked C++ sources call or define; so does every backticked name (`name`,
//           `Class::name`) in a row of an equation map, a table row that starts `| (N.M)`, such as
//           the chapters' "The equations in the code", and one of the files that row names holds
//           `Class::name(` (a member) or `name(`. Library namespaces (std::, Eigen::, ...) are not
//           checked.
//  copies   the lines after a line `<!-- copy of PATH -->` in a tracked .md file are the lines of the tracked
//           file PATH (from the repository's root), all of them in order: a results table copied into a
//           text, which must be copied again when its run is collected again.

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/process.hpp"

namespace {
namespace fs = std::filesystem;

struct Problem {
  std::string file;
  int line;
  std::string what;
};

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_markdown(const std::string& path) { return ends_with(path, ".md") || ends_with(path, ".MD"); }

// The tracked files, and every folder above one ("" is the root).
struct Tree {
  std::set<std::string> files, folders;
  bool file(const std::string& p) const { return files.count(p) > 0; }
  bool folder(const std::string& p) const { return folders.count(p) > 0; }
  bool has(const std::string& p) const { return file(p) || folder(p); }
};

// Which lines of a Markdown text are inside a fenced code block (``` or ~~~, the fence lines too).
std::vector<bool> fenced_lines(const std::vector<std::string>& lines) {
  std::vector<bool> fenced(lines.size(), false);
  char fence_char = 0;
  std::size_t fence_len = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::size_t at = l.find_first_not_of(" \t");
    std::size_t run_len = 0;
    if (at != std::string::npos && (l[at] == '`' || l[at] == '~'))
      while (at + run_len < l.size() && l[at + run_len] == l[at]) ++run_len;
    if (fence_char == 0) {
      if (run_len >= 3) {
        fence_char = l[at];
        fence_len = run_len;
        fenced[i] = true;
      }
    } else {
      fenced[i] = true;
      if (run_len >= fence_len && l[at] == fence_char && l.find_first_not_of(" \t", at + run_len) == std::string::npos)
        fence_char = 0;
    }
  }
  return fenced;
}

// The inline code spans of one line: [begin, end) of their contents. Backticks left open on the
// line are literal text (a span across lines is not recognised).
std::vector<std::pair<std::size_t, std::size_t>> code_spans(const std::string& l) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  std::size_t i = 0;
  while ((i = l.find('`', i)) != std::string::npos) {
    std::size_t n = 0;
    while (i + n < l.size() && l[i + n] == '`') ++n;
    const std::size_t begin = i + n;
    std::size_t j = begin, close = std::string::npos;
    while ((j = l.find('`', j)) != std::string::npos) {
      std::size_t m = 0;
      while (j + m < l.size() && l[j + m] == '`') ++m;
      if (m == n) {
        close = j;
        break;
      }
      j += m;
    }
    if (close == std::string::npos) {
      i = begin;
      continue;
    }
    spans.emplace_back(begin, close);
    i = close + n;
  }
  return spans;
}

// The line with its code spans (backticks included) blanked out.
std::string without_code(const std::string& l) {
  std::string out = l;
  for (const auto& [b, e] : code_spans(l)) {
    std::size_t from = b, to = e;
    while (from > 0 && out[from - 1] == '`') --from;
    while (to < out.size() && out[to] == '`') ++to;
    std::fill(out.begin() + static_cast<std::ptrdiff_t>(from), out.begin() + static_cast<std::ptrdiff_t>(to), ' ');
  }
  return out;
}

// UTF-8 decoding and encoding, for the slugs of headings that are not ASCII.
std::vector<char32_t> decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 1;
    char32_t cp = n == 1 ? c : n == 2 ? (c & 0x1Fu) : n == 3 ? (c & 0x0Fu) : (c & 0x07u);
    for (std::size_t k = 1; k < n && i + k < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3Fu);
    out.push_back(cp);
    i += n;
  }
  return out;
}

void encode(char32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// GitHub keeps letters, marks, numbers, '_', '-' and spaces. Beyond ASCII this approximates the
// Unicode classes: punctuation and symbol blocks are dropped, everything else kept.
bool kept_in_slug(char32_t c) {
  if (c < 0x80)
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == ' ';
  if (c >= 0xA0 && c <= 0xBF)
    return c == 0xAA || c == 0xB2 || c == 0xB3 || c == 0xB5 || c == 0xB9 || c == 0xBA || (c >= 0xBC && c <= 0xBE);
  if (c == 0xD7 || c == 0xF7) return false;
  if (c >= 0x2000 && c <= 0x206F) return c == 0x203F || c == 0x2040 || c == 0x2054;  // general punctuation
  if (c >= 0x20A0 && c <= 0x20CF) return false;                                      // currency
  if (c >= 0x2190 && c <= 0x2BFF) return false;  // arrows, mathematical operators, technical, shapes
  if (c >= 0x2E00 && c <= 0x2E7F) return false;  // supplemental punctuation
  if (c >= 0x3000 && c <= 0x303F) return false;  // CJK punctuation
  if (c >= 0xFE30 && c <= 0xFE6F) return false;  // compatibility and small forms
  if (c >= 0xFF00 && c <= 0xFF0F) return false;  // fullwidth punctuation
  if (c >= 0x1F000 && c <= 0x1FAFF) return false;  // emoji and pictographs
  return true;
}

char32_t lower(char32_t c) {
  if (c >= 'A' && c <= 'Z') return c + 32;
  if (c >= 0xC0 && c <= 0xDE && c != 0xD7) return c + 32;                 // Latin-1
  if (c >= 0x391 && c <= 0x3A9 && c != 0x3A2) return c + 32;              // Greek
  if (c >= 0x410 && c <= 0x42F) return c + 32;                            // Cyrillic
  if (c >= 0x100 && c <= 0x137 && c % 2 == 0) return c + 1;                // Latin Extended-A, its first part
  return c;
}

// GitHub's anchor of a heading's text (before duplicates are numbered).
std::string slug(std::string text) {
  static const std::regex link(R"(!?\[([^\]]*)\]\([^)]*\))"), tag(R"(<[^>]*>)");
  text = std::regex_replace(text, link, "$1");
  text = std::regex_replace(text, tag, "");
  std::string out;
  for (char32_t c : decode(text))
    if (kept_in_slug(c)) encode(c == ' ' ? U'-' : lower(c), out);
  return out;
}

// The anchors of a Markdown text: its headings' slugs and its <a id=...> / <a name=...>.
std::set<std::string> anchors(const std::string& text) {
  static const std::regex heading(R"(^ {0,3}#{1,6}(?:[ \t]+(.*?))?(?:[ \t]+#+)?[ \t]*$)");
  static const std::regex explicit_anchor(R"re(<a\s+(?:[^>]*\s)?(?:id|name)\s*=\s*["']([^"']*)["'])re",
                                          std::regex::icase);
  std::set<std::string> out;
  std::map<std::string, int> seen;
  const std::vector<std::string> lines = split_lines(text);
  const std::vector<bool> fenced = fenced_lines(lines);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (fenced[i]) continue;
    std::smatch m;
    if (std::regex_match(lines[i], m, heading)) {
      std::string title = m[1].str();
      std::erase(title, '`');
      const std::string s = slug(title);
      const int n = seen[s]++;
      out.insert(n == 0 ? s : fmt::format("{}-{}", s, n));
    }
    const std::string l = without_code(lines[i]);
    for (auto it = std::sregex_iterator(l.begin(), l.end(), explicit_anchor); it != std::sregex_iterator(); ++it)
      out.insert((*it)[1].str());
  }
  return out;
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// `path` (relative to folder `base`, or to the root if it starts with '/') as a path from the
// root without . and .. parts; false if it climbs out of the root.
bool normalise(const std::string& base, const std::string& path, std::string& out) {
  std::vector<std::string> parts;
  std::string joined = path.rfind('/', 0) == 0 ? path : base + "/" + path;
  std::istringstream in(joined);
  for (std::string part; std::getline(in, part, '/');) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (parts.empty()) return false;
      parts.pop_back();
    } else {
      parts.push_back(part);
    }
  }
  out.clear();
  for (const auto& p : parts) {
    if (!out.empty()) out += '/';
    out += p;
  }
  return true;
}

// The link destinations of a line (code spans blanked): [text](dest "title"), [text](<dest>).
std::vector<std::string> link_destinations(const std::string& l) {
  std::vector<std::string> out;
  for (std::size_t at = l.find("]("); at != std::string::npos; at = l.find("](", at + 2)) {
    if (at > 0 && l[at - 1] == '\\') continue;
    std::size_t i = at + 2;
    while (i < l.size() && l[i] == ' ') ++i;
    std::string dest;
    if (i < l.size() && l[i] == '<') {
      const std::size_t end = l.find('>', i);
      if (end == std::string::npos) continue;
      dest = l.substr(i + 1, end - i - 1);
    } else {
      int depth = 0;
      for (; i < l.size() && l[i] != ' ' && l[i] != '\t'; ++i) {
        if (l[i] == '(') ++depth;
        if (l[i] == ')' && depth-- == 0) break;
        dest += l[i];
      }
    }
    out.push_back(dest);
  }
  static const std::regex definition(R"(^ {0,3}\[[^\]]+\]:[ \t]*<?([^ \t>]+)>?.*$)");
  std::smatch m;
  if (std::regex_match(l, m, definition)) out.push_back(m[1].str());
  return out;
}

bool has_scheme(const std::string& dest) {
  static const std::regex scheme(R"(^[A-Za-z][A-Za-z0-9+.-]*:.*)");
  return std::regex_match(dest, scheme) || dest.rfind("//", 0) == 0;
}

// A word of a code span as a repository path, or "" if it is not one to check.
std::string path_word(std::string w, const std::set<std::string>& top_folders) {
  if (const std::size_t eq = w.rfind('='); eq != std::string::npos) w = w.substr(eq + 1);
  while (!w.empty() && (w.front() == '(' || w.front() == '"' || w.front() == '\'')) w.erase(0, 1);
  for (const char* placeholder : {"*", "?", "$", "<", ">", "{", "}", "[", "]", "NN", "N.k", "..."})
    if (w.find(placeholder) != std::string::npos) return "";
  w = w.substr(0, w.find_first_of(":#"));
  while (!w.empty() && std::string("),;.'\"").find(w.back()) != std::string::npos) w.pop_back();
  const std::size_t slash = w.find('/');
  if (slash == std::string::npos || top_folders.count(w.substr(0, slash)) == 0) return "";
  return w;
}

struct Checker {
  fs::path root;
  Tree tree;
  std::set<std::string> top_folders;
  std::map<std::string, std::set<std::string>> anchor_cache;
  std::vector<Problem> problems;
  int links = 0, paths = 0, copies = 0;
  // Backticked paths that are not tracked, to ask git whether it ignores them.
  std::vector<Problem> untracked_paths;
  std::vector<std::string> untracked_words;
  // Backticked calls, `name()` or `ns::Class::name()`, and the names called or defined in the C++ sources.
  std::vector<std::pair<Problem, std::string>> function_spans;
  std::set<std::string> source_functions;
  int functions = 0;
  // An equation map's row: its functions (as written) must be in one of its files.
  struct MapRow {
    std::string md;
    int line;
    std::vector<std::string> functions, files;
  };
  std::vector<MapRow> map_rows;

  // A code span that is one function named with empty parentheses: its last name; else "".
  static std::string function_name(const std::string& span) {
    static const std::regex call(R"(^((?:[A-Za-z_][A-Za-z0-9_]*::)*)(~?[A-Za-z_][A-Za-z0-9_]*)\(\)$)");
    std::smatch m;
    if (!std::regex_match(span, m, call)) return "";
    for (const char* outside : {"std::", "Eigen::", "boost::", "CLI::", "fmt::", "nlohmann::", "toml::", "doctest::"})
      if (m[1].str().rfind(outside, 0) == 0) return "";  // a library's function, not the project's
    return m[2].str();
  }

  void read_source(const std::string& text) {
    static const std::regex name(R"(([A-Za-z_][A-Za-z0-9_]*)\s*\()");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), name); it != std::sregex_iterator(); ++it)
      source_functions.insert((*it)[1].str());
  }

  // What a map row's file must hold for `span`: "Class::name(" for a member (the part before the
  // name starts upper-case: a class), else "name(".
  static std::string defined_as(const std::string& span) {
    const std::size_t sep = span.rfind("::");
    if (sep == std::string::npos) return span + "(";
    const std::size_t before = span.rfind("::", sep - 1);
    const std::size_t from = before == std::string::npos ? 0 : before + 2;
    const std::string owner = span.substr(from, sep - from);
    return (std::isupper(static_cast<unsigned char>(owner.front())) ? owner + "::" : "") + span.substr(sep + 2) + "(";
  }

  void report_functions() {
    std::map<std::string, std::string> texts;  // the files the map rows name, each read once
    auto text_of = [&](const std::string& file) -> const std::string& {
      auto it = texts.find(file);
      return it != texts.end() ? it->second : texts.emplace(file, read(root / file)).first->second;
    };
    for (const MapRow& row : map_rows) {
      if (row.files.empty()) continue;
      for (const std::string& f : row.functions) {
        if (!source_functions.count(bare_name(f))) continue;  // reported below: it is nowhere
        const std::string wanted = defined_as(f);
        bool found = false;
        for (const std::string& file : row.files)
          found = found || (tree.file(file) && text_of(file).find(wanted) != std::string::npos);
        if (!found)
          problems.push_back({row.md, row.line, fmt::format("`{}`: none of this equation map row's files ({}) holds "
                                                            "\"{}\"", f, fmt::join(row.files, ", "), wanted)});
      }
    }
    for (const auto& [p, name] : function_spans)
      if (!source_functions.count(name.front() == '~' ? name.substr(1) : name))
        problems.push_back({p.file, p.line, fmt::format("{}: no function {} is called or defined in the project's C++ "
                                                        "sources (renamed or removed?)", p.what, name)});
  }

  const std::set<std::string>& anchors_of(const std::string& md) {
    auto it = anchor_cache.find(md);
    if (it == anchor_cache.end()) it = anchor_cache.emplace(md, anchors(read(root / md))).first;
    return it->second;
  }

  std::string missing(const std::string& p) const {
    return fs::exists(root / p) ? "is not tracked by git (git add it?)" : "does not exist";
  }

  void check_link(const std::string& md, int line, const std::string& dest) {
    if (dest.empty() || has_scheme(dest)) return;
    ++links;
    const std::size_t hash = dest.find('#');
    const std::string path = percent_decode(dest.substr(0, std::min(hash, dest.find('?'))));
    const std::string anchor = hash == std::string::npos ? "" : percent_decode(dest.substr(hash + 1));
    std::string target = md;
    if (!path.empty()) {
      if (!normalise(fs::path(md).parent_path().string(), path, target)) {
        problems.push_back({md, line, fmt::format("link ({}) leads outside the repository", dest)});
        return;
      }
      if (!tree.has(target)) {
        problems.push_back({md, line, fmt::format("link ({}): {} {}", dest, target, missing(target))});
        return;
      }
    }
    if (anchor.empty() || !tree.file(target) || !is_markdown(target)) return;
    if (anchors_of(target).count(anchor) == 0)
      problems.push_back(
          {md, line, fmt::format("link ({}): {} has no heading or <a id> with anchor #{}", dest, target, anchor)});
  }

  // A code span that is one name, `name` or `ns::Class::name`: its last name; else "".
  static std::string bare_name(const std::string& span) {
    static const std::regex name(R"(^(?:[A-Za-z_][A-Za-z0-9_]*::)*([A-Za-z_][A-Za-z0-9_]*)$)");
    std::smatch m;
    return std::regex_match(span, m, name) ? m[1].str() : "";
  }

  // A row of an equation map, `| (6.1) | ... | `function` | ...`: its names are functions.
  static bool equation_map_row(const std::string& line) {
    static const std::regex row(R"(^\|\s*\([0-9]+\.[0-9]+\))");
    return std::regex_search(line, row);
  }

  void check_code_span(const std::string& md, int line, const std::string& span, bool map_row) {
    if (const std::string f = map_row ? bare_name(span) : ""; !f.empty()) {
      ++functions;
      function_spans.push_back({{md, line, "`" + span + "`"}, f});
      return;
    }
    if (const std::string f = function_name(span); !f.empty()) {
      ++functions;
      function_spans.push_back({{md, line, "`" + span + "`"}, f});
      return;
    }
    std::istringstream words(span);
    for (std::string w; words >> w;) {
      const std::string p = path_word(w, top_folders);
      if (p.empty()) continue;
      ++paths;
      const bool folder_only = p.back() == '/';
      const std::string bare = folder_only ? p.substr(0, p.find_last_not_of('/') + 1) : p;
      if (folder_only ? tree.folder(bare) : tree.has(bare)) continue;
      if (folder_only && tree.file(bare)) {
        problems.push_back({md, line, fmt::format("`{}`: {} is a file, not a folder", span, bare)});
        continue;
      }
      untracked_paths.push_back({md, line, fmt::format("`{}`: {} {}", span, bare, missing(bare))});
      untracked_words.push_back(bare);
    }
  }

  void check_markdown(const std::string& md, const std::string& text) {
    const std::vector<std::string> lines = split_lines(text);
    const std::vector<bool> fenced = fenced_lines(lines);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (fenced[i]) continue;
      const int line = static_cast<int>(i) + 1;
      for (const std::string& dest : link_destinations(without_code(lines[i]))) check_link(md, line, dest);
      const bool map_row = equation_map_row(lines[i]);
      MapRow row{md, line, {}, {}};
      for (const auto& [b, e] : code_spans(lines[i])) {
        const std::string span = lines[i].substr(b, e - b);
        check_code_span(md, line, span, map_row);
        if (!map_row) continue;
        if (!bare_name(span).empty()) row.functions.push_back(span);
        else if (tree.file(span)) row.files.push_back(span);
      }
      if (map_row) map_rows.push_back(std::move(row));
    }
    check_copies(md, lines, fenced);
  }

  void check_copies(const std::string& md, const std::vector<std::string>& lines, const std::vector<bool>& fenced) {
    static const std::regex mark(R"(^<!-- copy of (\S+) -->\s*$)");
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::smatch m;
      if (fenced[i] || !std::regex_match(lines[i], m, mark)) continue;
      ++copies;
      const std::string path = m[1].str();
      if (!tree.file(path)) {
        problems.push_back({md, static_cast<int>(i) + 1, fmt::format("copy of {}: not a tracked file", path)});
        continue;
      }
      std::vector<std::string> want = split_lines(read(root / path));
      while (!want.empty() && want.back().empty()) want.pop_back();
      for (std::size_t k = 0; k < want.size(); ++k)
        if (i + 1 + k >= lines.size() || lines[i + 1 + k] != want[k]) {
          const std::string what =
              fmt::format("copy of {}: its line {} is not this one (copy the file again)", path, k + 1);
          problems.push_back({md, static_cast<int>(i + 2 + k), what});
          break;
        }
    }
  }

  void check_control(const std::string& file, const std::string& text) {
    const auto ends = [&](const char* ext) { return file.ends_with(ext); };
    if (file.starts_with("tests/") || !(ends(".md") || ends(".cpp") || ends(".hpp"))) return;
    int line = 1, column = 1;
    bool reported = false;  // one problem per line
    for (const char ch : text) {
      const auto c = static_cast<unsigned char>(ch);
      if (c == '\n') {
        ++line;
        column = 1;
        reported = false;
        continue;
      }
      if (c < 0x20 && c != '\r' && !reported) {
        problems.push_back({file, line,
                            fmt::format("a control character (0x{:02x}) at column {}: remove it or write it "
                                        "as an escape",
                                        c, column)});
        reported = true;
      }
      ++column;
    }
  }

  void check_width(const std::string& file, const std::string& text) {
    constexpr std::size_t kLimit = 120;
    if (file.starts_with("exercises/") || !(file.ends_with(".cpp") || file.ends_with(".hpp"))) return;
    std::istringstream in(text);
    int line = 0;
    for (std::string l; std::getline(in, l);) {
      ++line;
      if (l.size() > kLimit)
        problems.push_back({file, line,
                            fmt::format("{} characters, above the limit of {} of .clang-format: clang-format "
                                        "--lines={}:{} {} breaks it",
                                        l.size(), kLimit, line, line, file)});
    }
  }

  void check_outside(const std::string& file, const std::string& text) {
    if (text.find('\0') != std::string::npos) return;  // binary
    const std::string folder = std::string("shared") + '/';
    const std::vector<std::string> lines = split_lines(text);
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (std::size_t at = lines[i].find(folder); at != std::string::npos; at = lines[i].find(folder, at + 1)) {
        const char before = at == 0 ? ' ' : lines[i][at - 1];
        if (std::isalnum(static_cast<unsigned char>(before)) || before == '_' || before == '-') continue;
        problems.push_back(
            {file, static_cast<int>(i) + 1,
             fmt::format("names {}, a folder outside the repository: point into the repository instead", folder)});
        break;
      }
  }

  // Drops the untracked backticked paths that git ignores (build/, runs/, ...); the rest are problems.
  bool report_unignored() {
    std::set<std::string> ignored;
    for (std::size_t from = 0; from < untracked_words.size(); from += 100) {
      std::string command = "git -C " + rl::shell_quote(root.string()) + " check-ignore --no-index --";
      for (std::size_t k = from; k < std::min(from + 100, untracked_words.size()); ++k) {
        command += ' ';
        command += rl::shell_quote(untracked_words[k]);
      }
      const rl::CommandOutput out = rl::run_command(command);
      if (out.status > 1) {
        fmt::print(stderr, "check_references: git check-ignore failed:\n{}", out.text);
        return false;
      }
      std::istringstream in(out.text);
      for (std::string l; std::getline(in, l);) ignored.insert(l);
    }
    for (std::size_t k = 0; k < untracked_words.size(); ++k)
      if (ignored.count(untracked_words[k]) == 0) problems.push_back(untracked_paths[k]);
    return true;
  }
};

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 2) {
    fmt::print(stderr, "usage: check_references ROOT\n");
    return 2;
  }
  Checker c;
  c.root = argv[1];
  if (!fs::exists(c.root / ".git")) {
    fmt::print("check_references: {} is not a git checkout (no .git); skipped\n", c.root.string());
    return 0;
  }
  const rl::CommandOutput listed = rl::run_command("git -C " + rl::shell_quote(c.root.string()) + " ls-files -z");
  if (listed.status != 0) {
    fmt::print(stderr, "check_references: git ls-files failed in {}:\n{}", c.root.string(), listed.text);
    return 2;
  }
  std::vector<std::string> files;
  for (std::size_t at = 0; at < listed.text.size();) {
    const std::size_t end = listed.text.find('\0', at);
    const std::string f = listed.text.substr(at, end - at);
    at = end == std::string::npos ? listed.text.size() : end + 1;
    if (f.empty() || !fs::exists(c.root / f)) continue;  // deleted in the working tree
    files.push_back(f);
    c.tree.files.insert(f);
    std::string folder = f;
    for (std::size_t slash; (slash = folder.rfind('/')) != std::string::npos;) {
      folder.resize(slash);
      c.tree.folders.insert(folder);
    }
    if (const std::size_t slash = f.find('/'); slash != std::string::npos) c.top_folders.insert(f.substr(0, slash));
  }
  c.tree.folders.insert("");
  int markdown = 0;
  for (const std::string& f : files) {
    const std::string text = read(c.root / f);
    if (is_markdown(f)) {
      ++markdown;
      c.check_markdown(f, text);
    }
    c.check_outside(f, text);
    c.check_control(f, text);
    c.check_width(f, text);
    const std::string ext = fs::path(f).extension().string();
    if (ext == ".cpp" || ext == ".hpp" || ext == ".h") c.read_source(text);
  }
  c.report_functions();
  if (!c.report_unignored()) return 2;
  std::stable_sort(c.problems.begin(), c.problems.end(), [](const Problem& a, const Problem& b) {
    return a.file != b.file ? a.file < b.file : a.line < b.line;
  });
  for (const Problem& p : c.problems) fmt::print("{}:{}: {}\n", p.file, p.line, p.what);
  fmt::print("check_references: {} tracked files, {} Markdown; {} links, {} backticked paths, {} backticked functions, "
             "{} copies; {} problems\n", files.size(), markdown, c.links, c.paths, c.functions, c.copies,
             c.problems.size());
  return c.problems.empty() ? 0 : 1;
} catch (const std::exception& e) {  // git could not be started
  fmt::print(stderr, "check_references: {}\n", e.what());
  return 2;
}
