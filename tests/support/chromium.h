#pragma once
// Headless Chromium for tests, driven over the DevTools protocol on a pipe
// (--remote-debugging-pipe: JSON messages ended by '\0', commands on fd 3,
// replies and events on fd 4). It loads local pages, a new tab each, and
// returns what the DevTools console would show as errors, and a screenshot.
//
// Why the protocol rather than scraping `--enable-logging=stderr --v=0`: that
// log shows uncaught exceptions and console calls but not failed resource
// loads (with Chromium 156 a missing <img> never appears in it), it is free
// text, and a --screenshot run gives no sign of when the page finished
// loading. Here errors arrive as structured events (Runtime.exceptionThrown,
// Runtime.consoleAPICalled of type error or assert, and Log.entryAdded of
// level error, which is where "Failed to load resource" comes from), the
// screenshot is taken after the load event, and everything is bounded by a
// deadline after which Chromium's process group is killed.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace nefbm::test {

inline const char* kChromium = "/usr/bin/chromium";

inline bool chromium_installed() { return ::access(kChromium, X_OK) == 0; }

struct PageVisit {
  std::vector<std::string> errors;  // console errors, uncaught exceptions, failed loads
  std::string screenshot_png;       // the viewport after the load event, PNG bytes
  std::string problem;              // why the visit did not complete (timeout, crash, protocol error)
  double seconds = 0;               // the visit's, the browser's launch apart
};

namespace chromium_detail {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

inline std::string base64_decode(const std::string& in) {
  std::string out;
  int bits = 0, value = 0;
  for (char c : in) {
    int d = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (d < 0) continue;  // padding
    value = (value << 6) | d;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((value >> bits) & 0xff);
    }
  }
  return out;
}

// Chromium in its own process group, talked to over the two pipes. The
// destructor kills the whole group (renderer, GPU and zygote processes too)
// and reaps the browser, so no test leaves a process behind.
class Browser {
 public:
  // `scratch_dir` holds the profile, the log and HOME (where Chromium's
  // crash handler keeps its database), so nothing is written elsewhere.
  Browser(const std::string& scratch_dir, Clock::time_point deadline) : deadline_(deadline) {
    int to_browser[2], from_browser[2];
    if (::pipe2(to_browser, O_CLOEXEC) != 0 || ::pipe2(from_browser, O_CLOEXEC) != 0)
      throw std::runtime_error("pipe failed");
    Launch l = launch_plan(scratch_dir);
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) exec_child(to_browser[0], from_browser[1], l);
    ::setpgid(pid_, pid_);  // also in the child: whichever runs first
    ::close(to_browser[0]);
    ::close(from_browser[1]);
    out_ = to_browser[1];
    in_ = from_browser[0];
    // A write to a browser that died must fail with EPIPE, not end the test.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &old_sigpipe_);
  }

  ~Browser() {
    ::close(out_);
    ::close(in_);
    // Let it exit on its own (after Browser.close), briefly. The exited browser
    // stays a zombie until reaped (WNOWAIT), so its group id cannot be reused
    // before the kill reaches what is left of the group.
    const auto grace = std::min(deadline_, Clock::now() + std::chrono::seconds(5));
    siginfo_t info{};
    while (Clock::now() < grace) {
      info.si_pid = 0;
      if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid == pid_) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    ::sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  }

  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;

  // Sends a command (to a page's session when `session` is not empty);
  // returns its id.
  int send(const std::string& method, const json& params, const std::string& session = "") {
    const int id = ++last_id_;
    json msg = {{"id", id}, {"method", method}, {"params", params}};
    if (!session.empty()) msg["sessionId"] = session;
    const std::string bytes = msg.dump() + '\0';
    for (size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(out_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) throw std::runtime_error(method + ": Chromium closed its pipe");
      done += static_cast<size_t>(n);
    }
    return id;
  }

  // send, then the reply's result; every event before it goes to `on_event`.
  template <class OnEvent>
  json call(const std::string& method, const json& params, const std::string& session, OnEvent&& on_event) {
    const int id = send(method, params, session);
    for (;;) {
      const json reply = next_message(method);
      if (!reply.contains("id")) {
        on_event(reply);
        continue;
      }
      if (reply["id"] != id) continue;
      if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
      return reply.value("result", json::object());
    }
  }

  // Reads events until `done` says so.
  template <class OnEvent>
  void wait_for(const std::string& what, OnEvent&& on_event_done) {
    while (!on_event_done(next_message(what))) {
    }
  }

 private:
  // Chromium's command line and environment (HOME in the scratch folder),
  // built before the fork: the child then makes only async-signal-safe calls.
  struct Launch {
    std::vector<std::string> args, env;
    std::string log;
    std::vector<char*> argv, envp;
  };

  static Launch launch_plan(const std::string& scratch_dir) {
    Launch l;
    l.args = {kChromium, "--headless=new", "--disable-gpu", "--remote-debugging-pipe",
              "--user-data-dir=" + scratch_dir + "/profile", "--no-first-run", "--no-default-browser-check",
              "--disable-extensions", "--disable-background-networking", "--hide-scrollbars", "--mute-audio"};
    if (::geteuid() == 0) l.args.push_back("--no-sandbox");  // Chromium refuses to run as root with its sandbox
    l.args.push_back("about:blank");
    for (char** e = environ; *e; ++e)
      if (std::string_view(*e).substr(0, 5) != "HOME=") l.env.push_back(*e);
    l.env.push_back("HOME=" + scratch_dir + "/home");
    l.log = scratch_dir + "/chromium.log";
    for (std::string& a : l.args) l.argv.push_back(a.data());
    for (std::string& e : l.env) l.envp.push_back(e.data());
    l.argv.push_back(nullptr);
    l.envp.push_back(nullptr);
    return l;
  }

  [[noreturn]] static void exec_child(int commands, int events, Launch& l) {
    ::setpgid(0, 0);
    // fds 3 and 4 are where --remote-debugging-pipe looks; move the pipes out
    // of the way first in case they are 3 or 4 already.
    const int c = ::fcntl(commands, F_DUPFD, 10), e = ::fcntl(events, F_DUPFD, 10);
    ::dup2(c, 3);
    ::dup2(e, 4);
    const int log = ::open(l.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execve(kChromium, l.argv.data(), l.envp.data());
    ::_exit(127);
  }

  json next_message(const std::string& waiting_for) {
    for (;;) {
      const size_t end = buffer_.find('\0');
      if (end != std::string::npos) {
        json j = json::parse(buffer_.substr(0, end));
        buffer_.erase(0, end + 1);
        return j;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
      if (left <= 0) throw std::runtime_error("timed out waiting for " + waiting_for);
      pollfd p{in_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[65536];
      const ssize_t n = ::read(in_, chunk, sizeof chunk);
      if (n <= 0) throw std::runtime_error("Chromium exited while waiting for " + waiting_for);
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

  Clock::time_point deadline_;
  pid_t pid_ = -1;
  int out_ = -1, in_ = -1, last_id_ = 0;
  std::string buffer_;
  struct sigaction old_sigpipe_ {};
};

// An error-level DevTools event as a line of text, or nothing for other events.
inline std::optional<std::string> error_of(const json& event) {
  const std::string method = event.value("method", "");
  const json& p = event.contains("params") ? event["params"] : json::object();
  if (method == "Runtime.exceptionThrown") {
    const json& d = p["exceptionDetails"];
    const std::string text = d.contains("exception") ? d["exception"].value("description", "") : "";
    return "exception: " + (text.empty() ? d.value("text", "") : text);
  }
  if (method == "Runtime.consoleAPICalled") {
    const std::string type = p.value("type", "");
    if (type != "error" && type != "assert") return std::nullopt;
    std::string text = "console." + type + ":";
    for (const json& a : p["args"]) text += " " + (a.contains("value") ? a["value"].dump() : a.value("description", ""));
    return text;
  }
  if (method == "Log.entryAdded" && p["entry"].value("level", "") == "error")
    return p["entry"].value("source", "") + ": " + p["entry"].value("text", "") + " " + p["entry"].value("url", "");
  if (method == "Inspector.targetCrashed") return "the page crashed";
  return std::nullopt;
}

}  // namespace chromium_detail

// One headless Chromium for a test: launched by the constructor, gone after
// the destructor (its process group killed; its crash handler, in a session
// of its own, follows within moments). `scratch_dir` holds all it writes
// (profile, log, HOME) and every one of its processes names that folder. All
// visits share one deadline, `timeout_s` after the launch: past it, a visit
// ends at once with `problem` saying so.
class HeadlessChromium {
 public:
  explicit HeadlessChromium(const std::string& scratch_dir, double timeout_s = 60)
      : browser_(prepared(scratch_dir),
                 chromium_detail::Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout_s * 1000))) {}

  ~HeadlessChromium() {
    try {
      browser_.send("Browser.close", nlohmann::json::object());  // it may exit before replying: not awaited
    } catch (const std::exception&) {
      // Already gone (a crash or a timeout): the process group is killed anyway.
    }
  }

  // Loads `html_file` in a new tab with a `width` x `height` viewport, waits
  // for its load event and two frames, collects its errors and screenshots it.
  PageVisit visit(const std::string& html_file, int width, int height) {
    using namespace chromium_detail;
    PageVisit v;
    const auto t0 = Clock::now();
    std::string s;  // the tab's session: only its events count
    const auto collect = [&](const json& event) {
      if (event.value("sessionId", "") != s) return;
      if (auto e = error_of(event)) v.errors.push_back(*e);
    };
    try {
      const std::string target = browser_.call("Target.createTarget", {{"url", "about:blank"}}, "", collect)["targetId"];
      s = browser_.call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, "", collect)["sessionId"];
      for (const char* domain : {"Runtime.enable", "Log.enable", "Page.enable"}) browser_.call(domain, json::object(), s, collect);
      browser_.call("Emulation.setDeviceMetricsOverride",
                    {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}}, s, collect);
      const json nav =
          browser_.call("Page.navigate", {{"url", "file://" + std::filesystem::absolute(html_file).string()}}, s, collect);
      if (nav.contains("errorText")) v.errors.push_back("navigation: " + nav["errorText"].get<std::string>());
      browser_.wait_for("the load event", [&](const json& event) {
        collect(event);
        return event.value("method", "") == "Page.loadEventFired" && event.value("sessionId", "") == s;
      });
      // Two frames and a moment more: late events (a failed load logged after
      // the load event) and the first paint are in before the screenshot.
      browser_.call("Runtime.evaluate",
                    {{"expression", "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 100))))"},
                     {"awaitPromise", true}},
                    s, collect);
      v.screenshot_png = base64_decode(browser_.call("Page.captureScreenshot", {{"format", "png"}}, s, collect).value("data", ""));
      browser_.call("Target.closeTarget", {{"targetId", target}}, "", collect);
    } catch (const std::exception& e) {
      v.problem = e.what();
    }
    v.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return v;
  }

 private:
  static std::string prepared(const std::string& scratch_dir) {
    std::filesystem::create_directories(scratch_dir + "/home");
    return scratch_dir;
  }

  chromium_detail::Browser browser_;
};

}  // namespace nefbm::test
