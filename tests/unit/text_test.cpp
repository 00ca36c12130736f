// The small text helpers of engine/core/text.hpp that outputs depend on.
#include <catch2/catch.hpp>

#include "core/text.hpp"

TEST_CASE("a CSV field is quoted with its quotes doubled (RFC 4180)") {
  CHECK(vrg::csv_quoted("samples=spiral,taps=4") == "\"samples=spiral,taps=4\"");
  CHECK(vrg::csv_quoted("samples=\"spiral\"") == "\"samples=\"\"spiral\"\"\"");
  CHECK(vrg::csv_quoted("") == "\"\"");
}
