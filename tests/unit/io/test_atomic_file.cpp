#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "repose/atomic_file.hpp"
#include "support/scratch_path.hpp"

namespace fs = std::filesystem;

TEST_CASE("write_text_atomically leaves only the final file", "[io]") {
  auto dir = support::scratch_path("atomic_test");
  fs::remove_all(dir);
  auto target = dir / "sub" / "out.txt";
  repose::write_text_atomically(target, "hello");
  std::ifstream in(target);
  std::string s;
  in >> s;
  CHECK(s == "hello");
  int n = 0;
  for (auto& e : fs::directory_iterator(target.parent_path())) {
    (void)e;
    ++n;
  }
  CHECK(n == 1);
  CHECK(repose::temporary_path_for(target).filename().string().rfind(".out.txt.tmp.", 0) == 0);
  fs::remove_all(dir);
}
