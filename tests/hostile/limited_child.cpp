#include "hostile/limited_child.h"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

extern char** environ;

namespace rc::hostile {

namespace fs = std::filesystem;

bool builtWithAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The resident memory of `pid` in bytes, 0 when it cannot be read (it has just exited).
unsigned long long residentBytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      unsigned long long kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

// In the child, between fork and exec: only async-signal-safe calls, and _exit on failure.
// In the child: errno to the parent through `fd`, then exit.
[[noreturn]] void failAndExit(int fd) {
  int e = errno;
  if (::write(fd, &e, sizeof e) < 0) {
    // nothing more to do: the parent then sees exit 127
  }
  ::_exit(127);
}

// `failed` is the write end of a close-on-exec pipe: the errno of a failed set-up or exec goes
// there, so that the parent can tell "could not run it" from the command's own exit status.
[[noreturn]] void becomeCommand(const std::vector<char*>& args, const std::vector<char*>& envp, const char* in,
                                const char* out, const char* err, const ChildLimits& limits, bool limitAddressSpace,
                                int failed) {
  auto die = [failed] { failAndExit(failed); };
  ::setpgid(0, 0);
  int fdIn = ::open(in, O_RDONLY);
  int fdOut = ::open(out, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int fdErr = ::open(err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fdIn < 0 || fdOut < 0 || fdErr < 0) die();
  ::dup2(fdIn, 0);
  ::dup2(fdOut, 1);
  ::dup2(fdErr, 2);
  struct rlimit none {0, 0};
  ::setrlimit(RLIMIT_CORE, &none);  // a crash is reported by its signal; no core files in /tmp
  if (limitAddressSpace) {
    struct rlimit as {limits.memoryBytes, limits.memoryBytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
  if (limits.asNobody) {
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) die();
  }
  ::execve(args[0], args.data(), envp.data());
  failAndExit(failed);
}

}  // namespace

ChildOutcome runLimited(const std::vector<std::string>& argv, const std::string& stdinPath, const fs::path& scratch,
                        const ChildLimits& limits, const std::vector<std::string>& env) {
  ChildOutcome o;
  static int counter = 0;
  const std::string stem = (scratch / ("child-" + std::to_string(++counter))).string();
  const std::string outPath = stem + ".out", errPath = stem + ".err";
  const std::string inPath = stdinPath.empty() ? "/dev/null" : stdinPath;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> envStrings(env);
  for (char** e = environ; *e; ++e) envStrings.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : envStrings) envp.push_back(e.data());
  envp.push_back(nullptr);
  const bool asan = builtWithAddressSanitizer();
  const bool limitAddressSpace = limits.memoryBytes != 0 && !asan;

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  int failedPipe[2];
  if (::pipe2(failedPipe, O_CLOEXEC) != 0) return o;
  pid_t pid = ::fork();
  if (pid < 0) return o;
  if (pid == 0) {
    ::close(failedPipe[0]);
    becomeCommand(args, envp, inPath.c_str(), outPath.c_str(), errPath.c_str(), limits, limitAddressSpace,
                  failedPipe[1]);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before we might signal it
  ::close(failedPipe[1]);
  int childErrno = 0;
  const bool setUpFailed = ::read(failedPipe[0], &childErrno, sizeof childErrno) == sizeof childErrno;
  ::close(failedPipe[0]);
  o.started = !setUpFailed;
  if (setUpFailed) o.startError = std::strerror(childErrno);

  int raw = 0;
  double stopAt = limits.wallSeconds;  // first SIGTERM, then SIGKILL a few seconds later
  bool terminated = false;
  auto pause = std::chrono::milliseconds(2);
  for (;;) {
    // Seen ended but not reaped (WNOWAIT): until it is reaped its id cannot be reused, so the
    // group kill below reaches only what it started.
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0) return o;
    if (info.si_pid == pid) break;
    if (limits.memoryBytes != 0 && asan && residentBytes(pid) > limits.memoryBytes && !o.overMemory) {
      o.overMemory = true;
      ::kill(-pid, SIGKILL);
    }
    if (elapsed() > stopAt) {
      o.timedOut = true;
      ::kill(-pid, terminated ? SIGKILL : SIGTERM);
      terminated = true;
      stopAt = elapsed() + limits.graceSeconds;
    }
    std::this_thread::sleep_for(pause);
    if (pause < std::chrono::milliseconds(20)) pause *= 2;
  }
  o.seconds = elapsed();
  ::kill(-pid, SIGKILL);  // whatever it started and left behind
  ::waitpid(pid, &raw, 0);
  o.exited = WIFEXITED(raw);
  if (o.exited) o.status = WEXITSTATUS(raw);
  else if (WIFSIGNALED(raw)) o.signal = WTERMSIG(raw);
  o.out = slurp(outPath);
  o.err = slurp(errPath);
  fs::remove(outPath);
  fs::remove(errPath);
  return o;
}

}  // namespace rc::hostile
