// The tolerances file of `accuracy` (docs/interface.md "Robot parameters"): groups, a leg's group
// and names, the more specific winning whatever the keys' order, and every way to be wrong.
// Breakage tried: the later key winning instead of the more specific (the precedence check
// dropped): the first test fails (leg 1's rail point takes the group's 0.1).
#include "io/tolerances_file.hpp"

#include <string>

#include <gtest/gtest.h>

#include "io/errors.hpp"

namespace hexaglide::io {
namespace {

/// The standard deviation the file gives parameter `name`, 0 where it left it out.
double sd_given(const Tolerances& t, const std::string& name) {
  for (std::size_t k = 0; k < t.parameters.size(); ++k)
    if (parameter_name(t.parameters[k]) == name) return t.sd[k];
  return 0.0;
}

std::string tolerances_error(const std::string& json) {
  try {
    parse_tolerances(json, "tol.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TolerancesFile, AGroupSetsEveryLegsComponentsAndTheMoreSpecificKeyWins) {
  // JSON objects come sorted: "legs.1.rail_point" < "legs.1.rail_point.x" < "rail_point", so the
  // group is read last and must not override the leg's group or the name.
  const Tolerances t = parse_tolerances(
      R"({"rail_point": 0.1, "legs.1.rail_point": 0.3, "legs.1.rail_point.x": 0.5, "bar_length": 0.05,
          "legs.3.bar_length": 0.2, "encoder_offset": 0})",
      "tol.json");
  EXPECT_EQ(t.parameters.size(), 18u);  // 12 rail points and 6 bars; the offsets exact
  EXPECT_EQ(sd_given(t, "legs.1.rail_point.x"), 0.5);
  EXPECT_EQ(sd_given(t, "legs.1.rail_point.y"), 0.3);
  EXPECT_EQ(sd_given(t, "legs.2.rail_point.x"), 0.1);
  EXPECT_EQ(sd_given(t, "legs.6.rail_point.y"), 0.1);
  EXPECT_EQ(sd_given(t, "legs.3.bar_length"), 0.2);
  EXPECT_EQ(sd_given(t, "legs.4.bar_length"), 0.05);
  EXPECT_EQ(sd_given(t, "legs.4.encoder_offset"), 0.0);
  // parameters_of's order: leg by leg, group by group.
  const std::vector<GeometryParameter> all = parameters_of(kGeometryGroups);
  std::size_t at = 0;
  for (const GeometryParameter& p : t.parameters) {
    while (at < all.size() && !(all[at] == p)) ++at;
    ASSERT_LT(at, all.size()) << parameter_name(p) << " out of order";
  }
}

TEST(TolerancesFile, EveryWayToBeWrongNamesTheFileAndTheKey) {
  struct Case {
    std::string json, message;
  };
  for (const Case& c :
       {Case{"{\"bar_lenght\": 0.1}", "tol.json: bar_lenght: not a parameter group"},
        Case{"{\"legs.7.bar_length\": 0.1}", "tol.json: legs.7.bar_length: not a parameter group"},
        Case{"{\"legs.3.rail_point.z\": 0.1}", "legs.3.rail_point.z: not a parameter group"},
        Case{"{\"bar_length\": -0.1}", "tol.json: bar_length: a standard deviation must be"},
        Case{"{\"bar_length\": \"0.1\"}", "tol.json: bar_length: expected a standard deviation"},
        Case{"{\"bar_length\": true}", "bar_length: expected a standard deviation"},
        Case{"{\"bar_length\": null}", "bar_length: expected a standard deviation"},
        Case{"{\"bar_length\": 1e400}", "tol.json: not valid JSON"},
        Case{"{\"bar_length\": 0.1", "tol.json: not valid JSON"}, Case{"[0.1]", "tol.json: expected an object"},
        Case{"{}", "tol.json: every standard deviation is zero"},
        Case{"{\"bar_length\": 0}", "tol.json: every standard deviation is zero"}}) {
    EXPECT_NE(tolerances_error(c.json).find(c.message), std::string::npos)
        << c.json << ": " << tolerances_error(c.json);
  }
  try {
    load_tolerances("/nonexistent/tol.json");
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read tolerances file '/nonexistent/tol.json'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hexaglide::io
