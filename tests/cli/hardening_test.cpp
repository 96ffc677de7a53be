// Hostile input (issue 18), as a user meets it on the command line: deep expressions, records
// that contain themselves, empty projects, unreadable folders and symbolic link loops, and
// control characters in messages.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "cli/cli_test_support.h"

namespace fs = std::filesystem;
using rc::testing::Files;
using rc::testing::runRobochart;
using rc::testing::TempProject;

namespace {

std::string repeat(std::string_view s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

// A machine whose state A's entry action is `x = <expr>`, in a module, and an assertion that
// holds.
Files deepModel(const std::string& expr) {
  return {{"m.rct", "stm S {\n  var x : int\n  initial i\n  state A { entry x = " + expr +
                        " }\n  transition t { from i to A }\n}\ncontroller C { sref s = S }\n"
                        "robotic platform P { }\nmodule M { rref p = P cref c = C }\n"},
          {"m.assertions", "assertion a : S is not deadlock-free\n"}};
}

bool crashed(const rc::testing::CommandResult& r) { return r.status >= 128 || r.status < 0; }

// --- A. deep expressions ---------------------------------------------------------------------

TEST(Hardening, DeepExpressionIsADiagnosticInEveryCommand) {
  TempProject p(deepModel(std::string("1") + repeat(" + 1", 15000)));
  const std::string where = (p.dir / "m.rct").string() + ":4:";
  for (std::string cmd : {"check ", "verify ", "format "}) {
    std::string target = cmd == "format " ? (p.dir / "m.rct").string() : p.path();
    auto r = runRobochart(cmd + target);
    EXPECT_FALSE(crashed(r)) << cmd << r.status;
    EXPECT_NE(r.status, 0) << cmd;
    EXPECT_NE(r.output.find(where), std::string::npos) << cmd << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find("expression nested too deeply (more than 500 levels); split it"), std::string::npos)
        << cmd << r.output.substr(0, 2000);
  }
}

// An expression just under the limit goes through every pass: type checker, printer,
// evaluator (verify, explore) and code generator.
TEST(Hardening, ExpressionAtTheLimitGoesThroughEveryPass) {
  std::string expr = "1";
  for (int i = 0; i < 245; ++i) expr += " - 1 + 1";  // 491 terms, value 1
  TempProject p(deepModel("(" + expr + ")"));
  auto check = runRobochart("check " + p.path());
  EXPECT_EQ(check.status, 0) << check.output.substr(0, 2000);
  auto format = runRobochart("format " + (p.dir / "m.rct").string());
  EXPECT_EQ(format.status, 0) << format.output.substr(0, 2000);
  EXPECT_NE(format.output.find("- 1 + 1 - 1"), std::string::npos);
  auto verify = runRobochart("verify " + p.path());
  EXPECT_EQ(verify.status, 0) << verify.output.substr(0, 2000);
  auto explore = runRobochart("explore " + p.path() + " --target S");
  EXPECT_EQ(explore.status, 0) << explore.output.substr(0, 2000);
  auto out = p.dir / "gen";
  auto generate = runRobochart("generate " + p.path() + " --module M -o " + out.string());
  EXPECT_EQ(generate.status, 0) << generate.output.substr(0, 2000);
  // Two brackets a level in the generated code: clang needs more than its default 256.
  std::ifstream cmake(out / "CMakeLists.txt");
  std::string text((std::istreambuf_iterator<char>(cmake)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("-fbracket-depth=2048"), std::string::npos) << text;
}

TEST(Hardening, FormatOfManyLongChainsIsFast) {
  TempProject p(deepModel(std::string("1") + repeat(" + 1", 490)));
  // 100 machines with one long chain each: about 50,000 operands in one file (0.3 s in a
  // release build, a few seconds with the sanitizers).
  std::string many;
  for (int i = 0; i < 100; ++i)
    many += "stm S" + std::to_string(i) + " {\n  var x : int\n  initial i\n  state A { entry x = 1" +
            repeat(" + 1", 490) + " }\n  transition t { from i to A }\n}\n";
  std::ofstream(p.dir / "many.rct") << many;
  auto start = std::chrono::steady_clock::now();
  auto r = rc::testing::runStdout("format " + (p.dir / "many.rct").string());
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, 0);
  EXPECT_LT(secs, 30.0);
  std::printf("[ info ] format of 100 chains of 491 terms: %.2f s\n", secs);
}

TEST(Hardening, DeepCspBlocksAreDiagnostics) {
  std::string chain = "a -> STOP";
  for (int i = 1; i < 20000; ++i) chain += " [] a -> STOP";
  TempProject p(Files{{"m.rct", "stm S {\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"},
                 {"m.assertions", std::string("csp P csp-begin\nchannel a\nP = ") + chain + std::string("\nQ = ") + repeat("(", 10000) +
                                      std::string("STOP") + repeat(")", 10000) + "\nassert Q :[deadlock free]\ncsp-end\n" +
                                      "assertion a : S is not deadlock-free\n"}});
  auto r = runRobochart("verify " + p.path());
  EXPECT_FALSE(crashed(r)) << r.status;
  EXPECT_NE(r.output.find("nested too deeply"), std::string::npos) << r.output.substr(0, 3000);
}

// --- B. a record type that contains itself ------------------------------------------------------

TEST(Hardening, RecursiveRecordIsRejectedByCheckAndNotACrashElsewhere) {
  for (std::string types : {std::string("datatype D {\n  x : D\n}\n"),
                            std::string("datatype E {\n  y : F\n}\ndatatype F {\n  z : E\n}\n"),
                            std::string("datatype D {\n  x : Seq(D)\n}\n")}) {
    std::string var = types.find("datatype D") != std::string::npos ? "D" : "E";
    TempProject p(Files{{"m.rct", types + "stm S {\n  var v : " + var +
                                 "\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"},
                   {"m.assertions", "assertion a : S is deadlock-free\n"}});
    auto check = runRobochart("check " + p.path());
    EXPECT_EQ(check.status, 1) << check.output;
    EXPECT_NE(check.output.find((p.dir / "m.rct").string() + ":1:10: error[RecordCycle]"), std::string::npos)
        << check.output;
    EXPECT_NE(check.output.find("contains itself"), std::string::npos) << check.output;
    for (std::string cmd : {"verify " + p.path(), "explore " + p.path() + " --target S",
                            "animate " + p.path() + " --target S </dev/null",
                            "generate " + p.path() + " --module S -o " + (p.dir / "gen").string()}) {
      auto r = runRobochart(cmd);
      EXPECT_FALSE(crashed(r)) << cmd << "\n" << r.output;
      EXPECT_NE(r.status, 0) << cmd << "\n" << r.output;
    }
  }
}

// --- C. an empty result is not success ---------------------------------------------------------

TEST(Hardening, CheckOfAFolderWithoutModelsFails) {
  TempProject p(Files{{"notes.txt", "nothing here\n"}});
  auto r = runRobochart("check " + p.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no model files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--allow-empty"), std::string::npos) << r.output;
  auto ok = runRobochart("check --allow-empty " + p.path());
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("0 files checked"), std::string::npos) << ok.output;
  auto j = rc::testing::runStdout("check --format json " + p.path());
  EXPECT_EQ(j.status, 2);
  auto json = nlohmann::json::parse(j.output, nullptr, false);
  ASSERT_FALSE(json.is_discarded()) << j.output;
  EXPECT_TRUE(json["diagnostics"].empty());
  EXPECT_EQ(json["errors"], 0);
  EXPECT_NE(json["error"].get<std::string>().find("no model files"), std::string::npos);
}

TEST(Hardening, VerifyWithoutAssertionsFails) {
  TempProject p(Files{{"m.rct", "stm S {\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"},
                 {"empty.assertions", "// nothing to verify yet\n"}});
  auto r = runRobochart("verify " + p.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no assertions to verify"), std::string::npos) << r.output;
  auto files = runRobochart("verify " + (p.dir / "m.rct").string() + " --assertions " +
                            (p.dir / "empty.assertions").string());
  EXPECT_EQ(files.status, 2) << files.output;
  auto ok = runRobochart("verify --allow-empty " + p.path());
  EXPECT_EQ(ok.status, 0) << ok.output;
  int status = 0;
  auto json = rc::testing::verifyJson(p.path(), &status);
  EXPECT_EQ(status, 2);
  EXPECT_TRUE(json["assertions"].empty());
  EXPECT_EQ(json["summary"]["holds"], 0);
  EXPECT_NE(json["error"].get<std::string>().find("no assertions to verify"), std::string::npos);
}

// --- D. unreadable folders, symbolic link loops -------------------------------------------------

// The user's project with an unreadable folder next to the models (the reproduction).
struct UnreadableProject {
  TempProject p{Files{}};
  UnreadableProject() {
    fs::create_directories(p.dir / "models");
    fs::create_directories(p.dir / "zzz/private");
    for (auto& e : fs::directory_iterator(fs::path(RC_SOURCE_DIR) / "examples/exploration-robot-v1"))
      fs::copy_file(e.path(), p.dir / "models" / e.path().filename());
    ::chmod((p.dir / "zzz/private").c_str(), 0);
  }
  ~UnreadableProject() { ::chmod((p.dir / "zzz/private").c_str(), 0755); }
};

// A model file in a folder that is a link to a device is named as such, never skipped (the
// folder's other models are still checked): exit 2, as for an unreadable file.
TEST(Hardening, ADeviceNamedLikeAModelInAFolderIsAnIoError) {
  rc::testing::TempProject p(rc::testing::Files{{"m.rct", "stm S {\n  initial i0\n  state A { }\n  transition t0 { from i0 to A }\n}\n"}});
  std::filesystem::create_symlink("/dev/zero", p.dir / "zero.rct");
  auto r = runRobochart("check " + p.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("zero.rct: is not a regular file"), std::string::npos) << r.output;
}

TEST(Hardening, UnreadableFolderIsAnIoError) {
  UnreadableProject u;
  // As root, chmod 000 does not stop reading: run the command as the user `nobody` then.
  std::string prefix;
  if (::geteuid() == 0) {
    if (::access("/usr/bin/setpriv", X_OK) != 0) GTEST_SKIP() << "running as root, and no setpriv to drop privileges";
    ::chmod(u.p.dir.c_str(), 0755);
    prefix = "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups ";
    auto probe = std::system((prefix + "test -r " + (u.p.dir / "zzz/private").string() + " -a -x " +
                              (u.p.dir / "zzz/private").string()).c_str());
    if (probe == 0) GTEST_SKIP() << "the unreadable folder is still readable (root without privilege dropping)";
    // The build tree may lie where `nobody` cannot go (a clone under /root).
    if (std::system((prefix + "test -x " + RC_ROBOCHART_BIN).c_str()) != 0)
      GTEST_SKIP() << "the user nobody cannot run " << RC_ROBOCHART_BIN;
  } else if (::access((u.p.dir / "zzz/private").c_str(), R_OK | X_OK) == 0) {
    GTEST_SKIP() << "the unreadable folder is still readable";
  }
  std::string cmd = prefix + RC_ROBOCHART_BIN + " check " + u.p.path() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_TRUE(pipe);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  int raw = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(raw));
  if (WEXITSTATUS(raw) == 0 && out.find("1 file checked") != std::string::npos && prefix.empty())
    GTEST_SKIP() << "the folder was read anyway";
  EXPECT_EQ(WEXITSTATUS(raw), 2) << out;
  EXPECT_NE(out.find((u.p.dir / "zzz/private").string()), std::string::npos) << out;
  EXPECT_NE(out.find("permission denied"), std::string::npos) << out;
  EXPECT_EQ(out.find("check passed"), std::string::npos) << out;
}

TEST(Hardening, SymbolicLinkLoopIsReportedAsALoop) {
  TempProject p(Files{{"m.rct", "stm S {\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"}});
  fs::create_directories(p.dir / "sub");
  fs::create_symlink("b", p.dir / "sub/a");
  fs::create_symlink("a", p.dir / "sub/b");
  auto inside = runRobochart("check " + p.path());
  EXPECT_EQ(inside.status, 2) << inside.output;
  EXPECT_NE(inside.output.find((p.dir / "sub/a").string() + ": symbolic link loop"), std::string::npos)
      << inside.output;
  EXPECT_EQ(inside.output.find("check passed"), std::string::npos) << inside.output;
  auto argument = runRobochart("check " + (p.dir / "sub/a").string());
  EXPECT_EQ(argument.status, 2) << argument.output;
  EXPECT_NE(argument.output.find("symbolic link loop"), std::string::npos) << argument.output;
  EXPECT_EQ(argument.output.find("no such file"), std::string::npos) << argument.output;
}

TEST(Hardening, DanglingModelLinkAndFileAsFolderAreIoErrors) {
  TempProject p(Files{{"m.rct", "stm S {\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"}});
  fs::create_symlink("gone.rct", p.dir / "link.rct");
  fs::create_symlink("gone.txt", p.dir / "link.txt");  // not a model file: ignored
  auto r = runRobochart("check " + p.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((p.dir / "link.rct").string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("link.txt"), std::string::npos) << r.output;
  auto f = runRobochart("check " + (p.dir / "m.rct/sub").string());
  EXPECT_EQ(f.status, 2) << f.output;
  EXPECT_NE(f.output.find("a part of the path is a file"), std::string::npos) << f.output;
}

// --- E. terminal safety ------------------------------------------------------------------------

TEST(Hardening, ControlCharactersInMessagesAreEscaped) {
  // ESC, a right-to-left override (U+202E), a C1 control (U+009B, CSI) in garbage and comments.
  TempProject p(Files{{"m.rct", "stm S { \x1b[31m }\n// \xe2\x80\xae evil \xc2\x9b\nstm T { $\xe2\x81\xa6 }\n"}});
  auto r = runRobochart("check " + p.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\xe2\x80\xae"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\xe2\x81\xa6"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\xc2\x9b"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\\x1b"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\\u2066"), std::string::npos) << r.output;
}

// Values quoted from the model (a string with a right-to-left override) in verify's
// counter-example and in animate's configurations.
TEST(Hardening, ModelTextInReportsIsEscaped) {
  TempProject p(Files{{"m.rct", "stm S {\n  var s : string = \"x\xe2\x80\xaey\"\n  initial i\n  state A { }\n"
                                "  transition t { from i to A }\n}\n"},
                      {"m.assertions", "assertion a : S is deadlock-free\n"}});
  auto verify = runRobochart("verify " + p.path());
  EXPECT_EQ(verify.status, 1) << verify.output;
  EXPECT_NE(verify.output.find("s = \"x\\u202ey\""), std::string::npos) << verify.output;
  EXPECT_EQ(verify.output.find("\xe2\x80\xae"), std::string::npos) << verify.output;
  auto animate = runRobochart("animate " + p.path() + " --target S </dev/null");  // the first step only
  EXPECT_NE(animate.output.find("s = \"x\\u202ey\""), std::string::npos) << animate.output;
  EXPECT_EQ(animate.output.find("\xe2\x80\xae"), std::string::npos) << animate.output;
}

TEST(Hardening, ByteOrderMarkIsAccepted) {
  TempProject p(Files{{"m.rct", "\xef\xbb\xbfstm S {\n  initial i\n  state A { }\n  transition t { from i to A }\n}\n"},
                 {"m.assertions", "\xef\xbb\xbf" "assertion a : S is not deadlock-free\n"}});
  auto r = runRobochart("check " + p.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("unexpected character"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// A device or a pipe given as a model or trace file is refused at once (it was read for ever),
// and so is a file larger than any model.
TEST(Hardening, NonRegularAndHugeFilesAreRefused) {
  auto r = rc::testing::runRobochart("check /dev/zero");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/dev/zero: is not a regular file"), std::string::npos) << r.output;
  rc::testing::TempProject p(rc::testing::Files{{"m.rct", "package P\n"}});
  const auto huge = p.dir / "huge.rct";
  { std::ofstream(huge) << ""; }
  std::filesystem::resize_file(huge, 65ull << 20);  // sparse: no disk space used
  r = rc::testing::runRobochart("check " + huge.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("is larger than 64 MiB"), std::string::npos) << r.output;
  r = rc::testing::runRobochart("conform " + p.path() + "/m.rct --target P::S --trace /dev/zero");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/dev/zero: is not a regular file"), std::string::npos) << r.output;
}

}  // namespace
