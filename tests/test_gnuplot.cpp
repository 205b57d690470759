// The gnuplot scripts of `analyze`: one PNG per plot, quoting, series without points left out.
#include <catch2/catch.hpp>

#include "core/research/gnuplot.hpp"

using namespace vp;
using Catch::Matchers::Contains;

TEST_CASE("gp_quote escapes backslashes and quotes", "[gnuplot]") {
  CHECK(gp_quote("a") == "\"a\"");
  CHECK(gp_quote("say \"x\"\\") == "\"say \\\"x\\\"\\\\\"");
}

TEST_CASE("a script draws each plot into its PNG, with named axes and series", "[gnuplot]") {
  Plot p("one.png", "T against M", "M/m", "T");
  p.logx = true;
  p.series.push_back({"with points", {{1, 2, 0.1}, {10, 3, 0.2}}});
  p.series.push_back({"empty", {}});
  p.functions.push_back("x title 'line'");
  Plot q("two.png", "nothing here", "x", "y");
  const std::string script = gnuplot({p, q});
  CHECK_THAT(script, Contains("one.png") && Contains("two.png"));
  CHECK_THAT(script, Contains("set logscale x"));
  CHECK_THAT(script, Contains("with points") && Contains("'line'"));
  CHECK_THAT(script, !Contains("'empty'") && !Contains("\"empty\""));  // a series without points is left out
  CHECK_THAT(script, Contains("T against M") && Contains("M/m"));
  CHECK_THAT(script, Contains("no data"));  // (the plot with nothing to draw says so)
}
