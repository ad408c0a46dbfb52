// The sources cite the design of record as "docs/design.md section N" (or "sections N, M",
// "sections N-M"): every such citation in the repository's sources, scripts, data and docs names
// a section that docs/design.md has ("## N. Title"), and nothing cites the design file that
// lives outside the repository under its old upper-case name.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The section numbers of docs/design.md: its headings "## N. Title".
std::set<int> design_sections(const std::string& markdown) {
  static const std::regex heading(R"(^## ([0-9]+)\. )");
  std::set<int> out;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) out.insert(std::stoi(m[1]));
  }
  return out;
}

/// Every section number cited in `text` ("section 8", "sections 4, 7 and 8", "sections 3-4").
std::vector<int> cited_sections(const std::string& text) {
  static const std::regex citation(
      R"(docs/design\.md,?\s+sections?\s+([0-9]+(?:\s*(?:-|,|and)\s*[0-9]+)*))");
  static const std::regex number("[0-9]+");
  std::vector<int> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), citation);
       it != std::sregex_iterator(); ++it) {
    const std::string list = (*it)[1];
    for (auto n = std::sregex_iterator(list.begin(), list.end(), number);
         n != std::sregex_iterator(); ++n) {
      out.push_back(std::stoi(n->str()));
    }
  }
  return out;
}

/// The text files of the source tree: every file but those under build*/ and hidden folders.
std::vector<fs::path> source_files(const fs::path& root) {
  static const std::set<std::string> kText{".cpp", ".hpp", ".h",  ".c", ".inc",   ".toml", ".md",
                                           ".txt", ".sh",  ".py", ".m", ".cmake", ".json"};
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind("build", 0) == 0 || name.rfind('.', 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() &&
        (kText.count(it->path().extension().string()) || name == "CMakeLists.txt")) {
      out.push_back(it->path());
    }
  }
  return out;
}

TEST(DesignCitations, CitedSectionsAreFoundByTheParser) {
  EXPECT_EQ(cited_sections("x (docs/design.md section 10) and docs/design.md sections 4, 7 and "
                           "8; docs/design.md sections 3-4"),
            (std::vector<int>{10, 4, 7, 8, 3, 4}));
  EXPECT_EQ(design_sections("# t\n## 1. A\ntext\n## 12. B\n### 3. not a section\n"),
            (std::set<int>{1, 12}));
}

TEST(DesignCitations, EveryCitationNamesASectionOfDocsDesign) {
  const fs::path root = PPFXT_SOURCE_DIR;
  const std::set<int> sections = design_sections(read_text(root / "docs/design.md"));
  ASSERT_GE(sections.size(), 10u) << "docs/design.md has no numbered sections";
  // Spelled in two pieces, so that this file does not cite it.
  const std::string old_name = std::string("DESIGN") + ".md";
  std::size_t citations = 0;
  for (const auto& file : source_files(root)) {
    const std::string text = read_text(file);
    const std::string where = fs::relative(file, root).string();
    EXPECT_EQ(text.find(old_name), std::string::npos)
        << where << " cites " << old_name
        << ", which is not in the repository: cite docs/design.md";
    for (int n : cited_sections(text)) {
      ++citations;
      EXPECT_TRUE(sections.count(n)) << where << " cites docs/design.md section " << n
                                     << ", which docs/design.md does not have";
    }
  }
  EXPECT_GT(citations, 30u) << "the sources' citations of docs/design.md were not found";
}

}  // namespace
