// Relations in generic functions' signatures (`?X <-> ?Y`): the parameter and the result are the
// set of their pairs (`robochart::Set<std::tuple<X, Y>, Cap1>`), the capacity a template
// parameter; a call binds the type parameters from a relation or from a set of pairs written as
// one. With the user's definitions the values are derived by hand from them (the semantics'
// functions have no body); with the skeleton's, which return the semantics' default, the trace
// is replayed on the semantics.
#include <gtest/gtest.h>

#include <fstream>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kModel = R"(package G
function swap(r : ?X <-> ?Y) : ?Y <-> ?X { }
function count(r : ?X <-> ?Y) : nat { }
interface I { event go event out : boolean <-> nat event n : nat }
robotic platform P { uses I }
stm S {
	uses I
	var r : nat <-> boolean = {(| 0, true |), (| 1, false |), (| 2, true |)}
	initial i0
	state A { }
	transition t0 { from i0 to A }
	transition t1 { from A to A trigger go action out ! swap(r) ; n ! count(r) ; n ! count({(| 3, 3 |)}) }
}
controller C { uses I sref t = S connection C on go to t on go connection t on out to C on out
	connection t on n to C on n }
module M { rref p = P cref c = C connection p on go to c on go ( _async ) connection c on out to p on out ( _async )
	connection c on n to p on n ( _async ) }
)";

// The user's definitions, as the generated declarations have them (type parameters: the
// result's, then the parameters'; then one capacity per set of pairs).
std::string definitions(bool exact) {
  const std::string nat = exact ? "std::int64_t" : "std::uint64_t";
  return "#pragma once\n#include <cstddef>\n#include <tuple>\n#include \"robochart/data.h\"\nnamespace fn {\n"
         "template <typename Y, typename X, std::size_t Cap1, std::size_t Cap2>\n"
         "robochart::Set<std::tuple<Y, X>, Cap2> swap(robochart::Set<std::tuple<X, Y>, Cap1> r) {\n"
         "  robochart::Set<std::tuple<Y, X>, Cap2> out;\n"
         "  for (const auto& p : r) out.insert(std::tuple<Y, X>(std::get<1>(p), std::get<0>(p)));\n"
         "  return out;\n}\n"
         "template <typename X, typename Y, std::size_t Cap1>\n" +
         nat + " count(robochart::Set<std::tuple<X, Y>, Cap1> r) { return static_cast<" + nat +
         ">(r.size()); }\n}  // namespace fn\n";
}

const BuiltProject& withDefinitions(bool exact) {
  static const std::string folder = modelFolder("generic-relations", kModel);
  const auto platform = testRoot() / (std::string("generic-relations-model-M") + (exact ? "-exact" : "")) / "platform";
  std::filesystem::create_directories(platform);
  std::ofstream(platform / "generic_functions.h") << definitions(exact);
  return builtModel(folder, "M", {}, exact);
}

std::vector<std::string> outputs(const std::vector<std::string>& trace) {
  std::vector<std::string> out;
  for (const auto& e : trace)
    if (e.find(".out.") != std::string::npos) out.push_back(e.substr(e.rfind("::") + 2));
  return out;
}

class GenericRelations : public ::testing::TestWithParam<bool> {};

TEST_P(GenericRelations, TheUsersDefinitionsGetTheSetsOfPairs) {
  const BuiltProject& p = withDefinitions(GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  const std::string header = readText(p.dir / "generated" / "functions.h");
  EXPECT_NE(header.find("template <typename Y, typename X, std::size_t Cap1 /* ?X * ?Y */, std::size_t Cap2 /* ?Y * ?X */>"),
            std::string::npos)
      << header;
  auto r = p.run("values", "go\n", "--cycles 1");
  EXPECT_EQ(r.status, 0) << r.messages;
  // swap turns every pair round (sorted again: false first); r has 3 pairs, the literal 1.
  const std::vector<std::string> expected = {"out.out.{(false, 1), (true, 0), (true, 2)}", "n.out.3", "n.out.1"};
  EXPECT_EQ(outputs(r.trace), expected);
}

// The skeleton returns the semantics' defaults (the empty relation, 0), so the trace is the
// model's.
TEST_P(GenericRelations, TheSkeletonGivesTheSemanticsDefaults) {
  static const std::string folder = modelFolder("generic-relations-skeleton", kModel);
  const BuiltProject& p = builtModel(folder, "M", {}, GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("defaults", "go\n", "--cycles 1");
  EXPECT_EQ(r.status, 0) << r.messages;
  const std::vector<std::string> expected = {"out.out.{}", "n.out.0", "n.out.0"};
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, {}, r.trace,
                        GetParam() ? semantics::DomainKind::Finite : semantics::DomainKind::Concrete),
            "");
}

INSTANTIATE_TEST_SUITE_P(Modes, GenericRelations, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return i.param ? "Exact" : "Native"; });

}  // namespace
}  // namespace rc::testing
