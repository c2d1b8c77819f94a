#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "repose/io/atomic_file.hpp"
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

TEST_CASE("a killed writer's temporary is removed, a live one's kept", "[io]") {
  auto dir = support::scratch_path("atomic_stale");
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto touch = [&](const std::string& name) { std::ofstream(dir / name) << "half"; };
  // A live writer other than this one: the parent (ctest, or the shell) runs while the test does.
  // This process's own pid would name the temporary that write_text_atomically itself renames.
  const std::string live = std::to_string(::getppid());
  touch(".out.txt.tmp.999999999");  // no such process (beyond pid_max)
  touch(".out.txt.tmp." + live);    // the parent process
  touch(".out.txt.tmp.1");          // init: alive, even if another user's
  touch(".other.txt.tmp.999999999");  // another file's
  touch(".out.txt.tmp.12x");          // not a temporary of the engine
  repose::write_text_atomically(dir / "out.txt", "hello");
  CHECK_FALSE(fs::exists(dir / ".out.txt.tmp.999999999"));
  for (const std::string name :
       {".out.txt.tmp." + live, std::string(".out.txt.tmp.1"), std::string(".other.txt.tmp.999999999"),
        std::string(".out.txt.tmp.12x"), std::string("out.txt")}) {
    INFO(name);
    CHECK(fs::exists(dir / name));
  }
  CHECK(repose::remove_stale_temporaries(dir / "other.txt") ==
        std::vector<fs::path>{dir / ".other.txt.tmp.999999999"});
  fs::remove_all(dir);
}
