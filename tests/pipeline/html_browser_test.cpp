// report.html in a real browser (headless Chromium over the DevTools
// protocol, tests/support/chromium.h): the page of a real run, with reports
// added, loads without a console error and draws something; and the checks
// themselves catch what they must (a broken image, a script error, a blank
// page, a hung browser). Skipped only when Chromium is not installed.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "image/png_file.h"
#include "reports/html_report.h"
#include "support/chromium.h"
#include "support/run_command.h"
#include "support/synthetic_run.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

constexpr int kWidth = 1200, kHeight = 2000;

#define SKIP_WITHOUT_CHROMIUM() \
  if (!test::chromium_installed()) GTEST_SKIP() << test::kChromium << " is not installed (Debian package chromium; tests/run installs it)"

// How much a screenshot shows: its distinct colours and the share of pixels
// that are not near-white.
struct Ink {
  size_t colours = 0;
  double non_white = 0;
};

Ink ink_of(const std::string& png_bytes, const std::string& scratch) {
  const std::string file = scratch + "/screenshot.png";
  test::write_bytes(file, png_bytes);
  const Image img = read_png(file, false);
  std::set<uint32_t> colours;
  size_t non_white = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      uint32_t code = 0;
      bool white = true;
      for (int c = 0; c < 3; ++c) {
        const auto v = static_cast<uint32_t>(p[c] * 255.0f + 0.5f);
        code = code << 8 | v;
        white = white && v >= 245;
      }
      colours.insert(code);
      non_white += !white;
    }
  return {colours.size(), static_cast<double>(non_white) / (static_cast<double>(img.width) * img.height)};
}

bool drawn(const Ink& ink) { return ink.colours >= 64 && ink.non_white >= 0.05; }

// Processes whose command line names `needle` (a visit's scratch folder).
int processes_naming(const std::string& needle) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = test::read_bytes(e.path().string() + "/cmdline");
    n += cmdline.find(needle) != std::string::npos;
  }
  return n;
}

// Whether every process naming `needle` is gone within two seconds (the
// crash handler, in a session of its own, exits once the browser has).
bool all_gone(const std::string& needle) {
  for (int i = 0; i < 100 && processes_naming(needle) > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return processes_naming(needle) == 0;
}

std::string visit_problem(const test::PageVisit& v) {
  std::string s = v.problem;
  for (const std::string& e : v.errors) s += "\n  " + e;
  return s;
}

}  // namespace

TEST(HtmlBrowser, TheReportOfARealRunLoadsCleanlyAndDrawsSomething) {
  SKIP_WITHOUT_CHROMIUM();
  // A real run of the furnace and the standard object gives the manifest and renders ...
  test::SyntheticRun run;
  const std::string job = run.path + "/job.yaml", results = run.path + "/results";
  const std::string scenes = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/";
  test::write_bytes(job, "job: html-test\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\n"
                         "  - id: \"0901\"\n    resolution: 12x12x24\nscenes:\n"
                         "  - scene: " + scenes + "furnace.yaml\n    spp: 2\n"
                         "  - scene: " + scenes + "standard-object.yaml\n    spp: 1\n    max_depth: 2\n");
  std::filesystem::remove(run.dir + "/manifest.json");
  const auto r = test::run_nefbm("--results " + results + " run " + job + " --threads 2 --run-id run-1");
  ASSERT_EQ(r.status, 0) << r.err;
  // ... and the synthetic reports (figures, tables, a missing figure, broken
  // summaries) are shown with it once the page is written again.
  write_html_report(run.dir);
  test::PageVisit v;
  {
    test::HeadlessChromium chromium(run.path + "/chromium");
    v = chromium.visit(run.dir + "/report.html", kWidth, kHeight);
  }
  ASSERT_EQ(v.problem, "") << visit_problem(v);
  EXPECT_TRUE(v.errors.empty()) << visit_problem(v);
  const Ink ink = ink_of(v.screenshot_png, run.path);
  EXPECT_TRUE(drawn(ink)) << ink.colours << " colours, " << ink.non_white << " not white";
  EXPECT_TRUE(all_gone(run.path + "/chromium"));
}

// A run compared with the one before (compare_to): its "Changes since"
// section's previews and heat maps load, and the page draws.
TEST(HtmlBrowser, TheChangesSinceTheLastRunLoadWithTheirImages) {
  SKIP_WITHOUT_CHROMIUM();
  test::TempDir d("html_changes");
  const std::string scenes = std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/";
  for (const char* seed : {"1", "2"}) {
    test::write_bytes(d.path + "/job.yaml", std::string("job: changes\nseed: ") + seed + "\ncompare_to: previous\nscenes:\n"
                      "  - scene: " + scenes + "furnace.yaml\n    spp: 4\n");
    const auto r = test::run_nefbm("--results " + d.path + "/results run " + d.path + "/job.yaml --run-id r" + seed);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const std::string page = d.path + "/results/changes/r2/report.html";
  ASSERT_NE(test::read_bytes(page).find("Changes since r1"), std::string::npos);
  test::PageVisit v;
  {
    test::HeadlessChromium chromium(d.path + "/chromium");
    v = chromium.visit(page, kWidth, kHeight);
  }
  ASSERT_EQ(v.problem, "") << visit_problem(v);
  EXPECT_TRUE(v.errors.empty()) << visit_problem(v);
  EXPECT_TRUE(drawn(ink_of(v.screenshot_png, d.path)));
}

// The checks above would pass on a page that is broken: this one is, in
// each of the ways they look for, and each is caught on its own.
TEST(HtmlBrowser, ABrokenImageAScriptErrorAConsoleErrorAndABlankPageAreCaught) {
  SKIP_WITHOUT_CHROMIUM();
  test::TempDir d("html_browser");
  test::write_bytes(d.path + "/broken.html",
                    "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>t</title></head><body>"
                    "<img src=\"not-there.png\" alt=\"\"><script>console.error('something <went> wrong');"
                    "no_such_function();</script></body></html>");
  test::PageVisit v;
  {
    test::HeadlessChromium chromium(d.path + "/chromium");
    v = chromium.visit(d.path + "/broken.html", kWidth, kHeight);
  }
  ASSERT_EQ(v.problem, "");
  ASSERT_EQ(v.errors.size(), 3u) << visit_problem(v);
  const auto caught = [&](const std::string& what) {
    return std::any_of(v.errors.begin(), v.errors.end(), [&](const std::string& e) { return e.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(caught("Failed to load resource: net::ERR_FILE_NOT_FOUND file://" + d.path + "/not-there.png")) << visit_problem(v);
  EXPECT_TRUE(caught("exception: ReferenceError: no_such_function is not defined")) << visit_problem(v);
  EXPECT_TRUE(caught("console.error: \"something <went> wrong\"")) << visit_problem(v);
  // Nothing drawn but a broken-image icon: blank.
  EXPECT_FALSE(drawn(ink_of(v.screenshot_png, d.path)));
  EXPECT_TRUE(all_gone(d.path + "/chromium"));
}

TEST(HtmlBrowser, AVisitPastItsDeadlineEndsAndLeavesNoProcess) {
  SKIP_WITHOUT_CHROMIUM();
  test::TempDir d("html_browser");
  test::write_bytes(d.path + "/page.html", "<!DOCTYPE html><title>t</title><p>hello</p>");
  const auto t0 = std::chrono::steady_clock::now();
  {
    test::HeadlessChromium chromium(d.path + "/chromium", 0.2);
    const test::PageVisit v = chromium.visit(d.path + "/page.html", kWidth, kHeight);
    EXPECT_NE(v.problem.find("timed out"), std::string::npos) << v.problem;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  EXPECT_TRUE(all_gone(d.path + "/chromium"));
}

}  // namespace nefbm
