// Fuzz target: the events of a recorded trace, as `robochart conform` replays them. The input's
// lines are events replayed on a small module with typed inputs and outputs (real, int, enum,
// record, sequence), in the concrete domain that conform uses; every input must end in a
// verdict or an error.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sema/driver.h"
#include "semantics/instantiation.h"
#include "semantics/replay.h"
#include "semantics/system.h"

namespace {

const char* kModel = R"(package f
enumeration Dir { left right }
datatype Pose { x : real y : real }
interface I { event go : real event turn : Dir event count : int event at : Pose event path : Seq(nat) event done }
stm S {
  uses I
  var r : real var n : int var d : Dir var p : Pose var s : Seq(nat)
  initial i0 state A { } state B { }
  transition t0 { from i0 to A }
  transition t1 { from A to B trigger go ? r action count ! (n + 1) }
  transition t2 { from B to A trigger turn ? d action at ! p }
  transition t3 { from A to A trigger path ? s action done }
}
controller C { uses I sref s = S
  connection C on go to s on go connection C on turn to s on turn connection s on count to C on count
  connection s on at to C on at connection C on path to s on path connection s on done to C on done }
robotic platform P { uses I }
module M { rref p = P cref c = C
  connection p on go to c on go ( _async ) connection p on turn to c on turn ( _async )
  connection c on count to p on count ( _async ) connection c on at to p on at ( _async )
  connection p on path to c on path ( _async ) connection c on done to p on done ( _async ) }
)";

struct Fixture {
  std::unique_ptr<rc::sema::Project> project;
  std::unique_ptr<rc::semantics::Instantiation> instantiation;
  Fixture() {
    project = rc::sema::checkBuffers({{"f.rct", kModel}});
    rc::semantics::InstantiationRequest request;
    request.timed = true;
    request.domain = rc::semantics::DomainKind::Concrete;
    instantiation = rc::semantics::instantiate(project->model, request, project->diags);
  }
};

const rc::ast::Decl* moduleOf(const rc::sema::Model& model) {
  for (const auto& [decl, name] : model.qualifiedName)
    if (name == "f::M") return decl;
  return nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Fixture fixture;  // the model is the same for every input
  if (!fixture.instantiation) return 0;
  const rc::ast::Decl* module = moduleOf(fixture.project->model);
  if (!module) return 0;
  rc::semantics::SystemOptions options;
  options.timed = true;
  options.replay = true;
  rc::DiagnosticEngine diags;
  auto system = rc::semantics::buildSystem(fixture.project->model, *module, *fixture.instantiation, options, diags);
  if (!system) return 0;
  std::vector<std::string> events;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line) && events.size() < 200;)
    if (!line.empty()) events.push_back(system->canonicalEvent(line));
  rc::semantics::ReplayOptions replay;
  replay.maxStates = 20000;
  rc::semantics::replayTrace(*system, events, replay);
  return 0;
}
