// The toolkit functions generate implements that no other generated-code test calls: concat,
// reverse, last, diff, inter, notin, subseteq, hasMax, and the relation_toolkit's rimage, rres,
// dsub and second — each as the semantics computes it. The expected values are derived by
// hand; the trace is replayed on the semantics (conform), which must allow exactly these outputs.
#include <gtest/gtest.h>

#include "codegen/generated_project.h"
#include "codegen/trace_replay.h"

namespace rc::testing {
namespace {

const char* kRest = R"(package T
import set_toolkit::*
import sequence_toolkit::*
import relation_toolkit::*
interface I { event a : int event hi : int event ok : boolean event d : Set(int) event w : Seq(int)
	event rs : int <-> int }
robotic platform P { uses I }
stm S {
	uses I
	var s : Set(int) = {1, 2}, x : int, q : Seq(int) = <5>, none : Set(int) = {},
		rel : int <-> int = {(| 1, 10 |), (| 2, 20 |), (| 3, 30 |)}
	initial i0
	state A { }
	transition t0 { from i0 to A }
	transition t1 { from A to A trigger a ? x action q = concat(q, <x>) ; w ! q ; w ! reverse(q) ;
		d ! diff(s, {x}) ; d ! inter(s, {x, 2}) ; ok ! notin(x, s) ; ok ! subseteq({x}, s) ;
		ok ! hasMax(s) ; ok ! hasMax(none) ; hi ! last(q) ; d ! rimage(rel, {x, 3}) ;
		rs ! rres(rel, {10, 20}) ; rs ! dsub({x}, rel) ; hi ! second((| x, 7 |)) }
}
controller C { uses I sref t = S connection C on a to t on a
	connection t on hi to C on hi connection t on ok to C on ok connection t on d to C on d
	connection t on w to C on w connection t on rs to C on rs }
module M { rref p = P cref c = C connection p on a to c on a ( _async )
	connection c on hi to p on hi ( _async ) connection c on ok to p on ok ( _async )
	connection c on d to p on d ( _async ) connection c on w to p on w ( _async )
	connection c on rs to p on rs ( _async ) }
)";

std::vector<std::string> outputs(const std::vector<std::string>& trace) {
  std::vector<std::string> out;
  for (const auto& e : trace)
    if (e.find(".out.") != std::string::npos) out.push_back(e.substr(e.rfind("::") + 2));
  return out;
}

TEST(GeneratedToolkit, TheRestOfTheToolkitsAsTheSemanticsComputesThem) {
  const BuiltProject& p = builtModel(modelFolder("toolkit-rest", kRest), "M", {});
  ASSERT_TRUE(p.error.empty()) << p.error;
  auto r = p.run("rest", "a.1\na.3\n", "--cycles 2");
  EXPECT_EQ(r.status, 0) << r.messages;
  // s = {1, 2}, rel = {(1, 10), (2, 20), (3, 30)} throughout.
  // a.1: q = <5, 1>; {1, 2} \ {1} = {2}; {1, 2} ∩ {1, 2}; 1 ∈ s; {1} ⊆ s; s has a maximum, {}
  // none; rel's image of {1, 3} is {10, 30}; rel ▷ {10, 20} keeps (1, 10), (2, 20); {1} ⩤ rel
  // drops (1, 10).
  // a.3: q = <5, 1, 3>; 3 ∉ s: diff keeps s, inter is {2}; the image of {3} is {30}; {3} ⩤ rel
  // drops (3, 30).
  const std::vector<std::string> expected = {
      "w.out.<5, 1>", "w.out.<1, 5>", "d.out.{2}", "d.out.{1, 2}", "ok.out.false", "ok.out.true",
      "ok.out.true", "ok.out.false", "hi.out.1", "d.out.{10, 30}", "rs.out.{(1, 10), (2, 20)}",
      "rs.out.{(2, 20), (3, 30)}", "hi.out.7",
      "w.out.<5, 1, 3>", "w.out.<3, 1, 5>", "d.out.{1, 2}", "d.out.{2}", "ok.out.true", "ok.out.false",
      "ok.out.true", "ok.out.false", "hi.out.3", "d.out.{30}", "rs.out.{(1, 10), (2, 20)}",
      "rs.out.{(1, 10), (2, 20)}", "hi.out.7"};
  EXPECT_EQ(outputs(r.trace), expected);
  EXPECT_EQ(replayTrace(p.project->model, *p.module, {}, r.trace, semantics::DomainKind::Concrete), "");
}

}  // namespace
}  // namespace rc::testing
