// check_listings: every labelled C++ listing in the chapter texts must be the code it names.
// A listing is a ```cpp block whose first line is `// path/to/file[, anything]`; its other lines
// (blank lines ignored) must appear in that file in order, as contiguous runs separated by lines
// that are just `...` (the "unchanged lines" mark of the texts). Exit 1 on any mismatch.
//   check_listings ROOT FILE.md...
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> non_blank_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(line);
  return out;
}

std::string read(const std::string& path, bool& ok) {
  std::ifstream in(path);
  ok = static_cast<bool>(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: check_listings ROOT FILE.md...\n");
    return 2;
  }
  const std::string root = argv[1];
  int listings = 0, bad = 0;
  for (int f = 2; f < argc; ++f) {
    bool ok = false;
    const std::string md = read(argv[f], ok);
    if (!ok) {
      std::fprintf(stderr, "check_listings: cannot read %s\n", argv[f]);
      return 2;
    }
    for (std::size_t at = md.find("```cpp\n"); at != std::string::npos; at = md.find("```cpp\n", at)) {
      const std::size_t begin = at + 7, end = md.find("```", begin);
      if (end == std::string::npos) break;
      const std::vector<std::string> lines = non_blank_lines(md.substr(begin, end - begin));
      at = end + 3;
      if (lines.empty() || lines[0].rfind("// ", 0) != 0) continue;
      std::string path = lines[0].substr(3);
      path = path.substr(0, path.find_first_of(" ,"));
      if (path.find('/') == std::string::npos) continue;  // a comment, not a file label
      ++listings;
      bool src_ok = false;
      const std::vector<std::string> src = non_blank_lines(read(root + "/" + path, src_ok));
      if (!src_ok) {
        std::printf("%s: listing labelled %s: no such file\n", argv[f], path.c_str());
        ++bad;
        continue;
      }
      std::vector<std::vector<std::string>> segments(1);
      for (std::size_t i = 1; i < lines.size(); ++i) {
        const std::size_t first = lines[i].find_first_not_of(' ');
        if (lines[i].compare(first, std::string::npos, "...") == 0) segments.emplace_back();
        else segments.back().push_back(lines[i]);
      }
      std::size_t pos = 0;
      for (const auto& seg : segments) {
        if (seg.empty()) continue;
        bool found = false;
        for (std::size_t i = pos; i + seg.size() <= src.size() && !found; ++i) {
          bool match = true;
          for (std::size_t k = 0; k < seg.size() && match; ++k) match = src[i + k] == seg[k];
          if (match) {
            found = true;
            pos = i + seg.size();
          }
        }
        if (!found) {
          std::printf("%s: a listing of %s does not match the code; first line of the part: %s\n", argv[f],
                      path.c_str(), seg.front().c_str());
          ++bad;
          break;
        }
      }
    }
  }
  std::printf("check_listings: %d labelled listings, %d mismatched\n", listings, bad);
  return bad ? 1 : 0;
}
