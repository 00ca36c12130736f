// A run's outputs are committed together or not at all (io/output_batch.hpp, docs/reliability.md): a failure while
// writing any of them, or while renaming any of them into place, leaves every target as it was and no temporary.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/temp_dir.hpp"
#include "core/diagnostics.hpp"
#include "io/output_batch.hpp"

namespace fs = std::filesystem;
using namespace vrg;

using vrg::test::listing;
using vrg::test::read_text;
using vrg::test::temp_dir;

TEST_CASE("an output batch replaces every target only at commit") {
  const fs::path dir = temp_dir("commit");
  std::ofstream(dir / "a.exr") << "old a";
  io::OutputBatch batch;
  batch.add((dir / "a.exr").string(), "new a");
  batch.add((dir / "b.png").string(), "new b");
  CHECK(read_text(dir / "a.exr") == "old a");  // written to temporaries only
  CHECK_FALSE(fs::exists(dir / "b.png"));
  batch.commit();
  CHECK(read_text(dir / "a.exr") == "new a");
  CHECK(read_text(dir / "b.png") == "new b");
  CHECK(listing(dir) == std::vector<std::string>{"a.exr", "b.png"});
}

TEST_CASE("a later output that cannot be written leaves the earlier ones as they were") {
  const fs::path dir = temp_dir("add");
  std::ofstream(dir / "a.exr") << "old a";
  {
    io::OutputBatch batch;
    batch.add((dir / "a.exr").string(), "new a");
    CHECK_THROWS_WITH(batch.add((dir / "missing" / "b.exr").string(), "new b"),
                      "cannot write '" + (dir / "missing" / "b.exr").string() + "': folder '" +
                          (dir / "missing").string() + "' does not exist");
  }  // never committed
  CHECK(read_text(dir / "a.exr") == "old a");
  CHECK(listing(dir) == std::vector<std::string>{"a.exr"});
}

TEST_CASE("a rename that fails during commit undoes the renames before it") {
  const fs::path dir = temp_dir("rollback");
  std::ofstream(dir / "a.exr") << "old a";
  io::OutputBatch batch;
  batch.add((dir / "a.exr").string(), "new a");
  batch.add((dir / "new.exr").string(), "new file");
  batch.add((dir / "c.exr").string(), "new c");
  fs::create_directories(dir / "c.exr" / "inside");  // appears after the check in add(): the rename must fail
  CHECK_THROWS_WITH(batch.commit(), Catch::Contains("cannot write '" + (dir / "c.exr").string() + "': ") &&
                                        Catch::EndsWith("; the outputs written before it were undone"));
  CHECK(read_text(dir / "a.exr") == "old a");    // the old file is back
  CHECK_FALSE(fs::exists(dir / "new.exr"));  // a file that did not exist before does not exist after
  CHECK(listing(dir) == std::vector<std::string>{"a.exr", "c.exr"});  // no temporary, no kept old file
}

TEST_CASE("a first rename that fails leaves every target as it was and says no output was written") {
  const fs::path dir = temp_dir("first");
  io::OutputBatch batch;
  batch.add((dir / "a.exr").string(), "new a");
  batch.add((dir / "b.exr").string(), "new b");
  fs::create_directories(dir / "a.exr" / "inside");
  CHECK_THROWS_WITH(batch.commit(), Catch::EndsWith("; no output was written"));
  CHECK_FALSE(fs::exists(dir / "b.exr"));
  CHECK(listing(dir) == std::vector<std::string>{"a.exr"});
}

TEST_CASE("outputs that name one file are an input error naming both options") {
  CHECK_NOTHROW(io::check_distinct_outputs({{"--csv", "a.csv"}, {"--json", "a.json"}, {"--plot", ""}}));
  try {
    io::check_distinct_outputs({{"--csv", "x/../t.out"}, {"--json", "t.out"}});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.diagnostics().format() ==
          "--json t.out: error: 't.out' is also written by --csv x/../t.out; give each output its own file\n");
  }
}
