// report.html: from synthetic run folders, what the page shows (escaped),
// what it shows instead of a missing or malformed piece, that its tags
// balance; and the real binary writing it at the end of run and merge.

#include "reports/html_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "job_spec.h"
#include "support/run_command.h"
#include "support/synthetic_run.h"
#include "support/temp_files.h"

namespace nefbm {

namespace {

using test::read_bytes;
using test::SyntheticRun;

std::string page_of(const std::string& run_dir) {
  write_html_report(run_dir);
  return read_bytes(run_dir + "/report.html");
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The HTML between the first `from` and the next `to` after it.
std::string between(const std::string& html, const std::string& from, const std::string& to) {
  const size_t a = html.find(from);
  if (a == std::string::npos) return "";
  const size_t b = html.find(to, a);
  return html.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// Whether every element opened is closed, in order (void elements and
// self-closed SVG elements apart; <style> content skipped); the first
// mismatch otherwise.
std::string unbalanced_tag(const std::string& html) {
  static const std::set<std::string> void_elements = {"area", "base", "br", "col", "embed", "hr", "img",
                                                      "input", "link", "meta", "source", "track", "wbr"};
  std::vector<std::string> open;
  for (size_t i = html.find('<'); i != std::string::npos; i = html.find('<', i + 1)) {
    if (html.compare(i, 2, "<!") == 0) continue;  // doctype
    const size_t end = html.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    const bool closing = html[i + 1] == '/';
    const size_t name_start = i + (closing ? 2 : 1);
    const size_t name_end = html.find_first_of(" \t\n/>", name_start);
    const std::string name = html.substr(name_start, name_end - name_start);
    if (closing) {
      if (open.empty() || open.back() != name) return "</" + name + "> closes <" + (open.empty() ? "" : open.back()) + ">";
      open.pop_back();
    } else if (!void_elements.count(name) && html[end - 1] != '/') {
      open.push_back(name);
      if (name == "style") i = html.find("</style>", i) - 1;
    }
    i = std::max(i, end);
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

}  // namespace

TEST(HtmlReport, ShowsTheRunItsOutcomeAndItsFailures) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  EXPECT_NE(html.find("<h1>html-test</h1>"), std::string::npos);
  EXPECT_NE(html.find("run run-1"), std::string::npos);
  EXPECT_NE(html.find("12.50 s"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"badge failed\">failed</span>"), std::string::npos);
  EXPECT_NE(html.find("jobs/html &lt;test&gt;.yaml"), std::string::npos);
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC)")));
  // Counts by kind and status: the three cached tiles and the skipped one.
  const std::string counts = between(html, "<table class=\"counts\">", "</table>");
  EXPECT_NE(counts.find("<tr><th>tile</th><td class=\"n\"></td><td class=\"n\">3</td>"), std::string::npos) << counts;
  EXPECT_NE(counts.find("<td class=\"n bad\">1</td>"), std::string::npos);
  // Every failed artifact with its error, escaped; a skipped one is only counted.
  const std::string failed = between(html, "<ul class=\"failures\">", "</ul>");
  EXPECT_NE(failed.find("<b>table 0901 B 32x32x64</b>: <span class=\"error\">material &lt;0901&gt; &amp; &quot;broken&quot;</span>"),
            std::string::npos)
      << failed;
  EXPECT_EQ(count(failed, "<li>"), 1);
}

TEST(HtmlReport, ShowsEachRenderLinkingItsExr) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  const std::string renders = between(html, "<section id=\"renders\"", "</section>");
  EXPECT_NE(renders.find("<a href=\"furnace/preview.png\"><img src=\"furnace/preview.png\" alt=\"furnace\" width=\"64\" "
                         "height=\"48\" class=\"pixelated\"></a>"),
            std::string::npos)
      << renders;
  EXPECT_NE(renders.find("<a class=\"file\" href=\"furnace/image.exr\">image.exr</a>"), std::string::npos);
  // The merge that did not run shows its status and why, not an image.
  EXPECT_NE(renders.find("<span class=\"badge skipped\">skipped</span> <span class=\"error\">needs tile "
                         "&lt;standard-object&gt; #0, which skipped</span>"),
            std::string::npos);
  EXPECT_EQ(count(renders, "<img"), 1);
}

TEST(HtmlReport, AMissingPreviewIsAWarningNotABrokenImage) {
  SyntheticRun run;
  std::filesystem::remove(run.dir + "/furnace/preview.png");
  const std::string html = page_of(run.dir);
  EXPECT_NE(html.find("<b>Warning</b> furnace/preview.png is missing.</div>"), std::string::npos);
  EXPECT_EQ(html.find("furnace/preview.png\""), std::string::npos);
}

TEST(HtmlReport, ShowsAReportsSummaryFlagsAndSectionsEscaped) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  const std::string energy = between(html, "<section id=\"report-energy\"", "<section id=\"report-sweep\"");
  ASSERT_FALSE(energy.empty());
  EXPECT_NE(energy.find("<h2>Grazing-angle energy <span class=\"kind\">energy</span></h2>"), std::string::npos);
  EXPECT_NE(energy.find("<li>Gloss Paint on Metal G exceeds albedo 1 from theta_i = 84 deg</li>"), std::string::npos);
  EXPECT_NE(energy.find("<li>a &lt; b &amp; c &quot;d&quot;</li>"), std::string::npos);
  EXPECT_NE(energy.find("<li class=\"flag error\"><span class=\"level\">error</span> albedo &gt; 1 at &lt;84 deg&gt; &amp; above</li>"),
            std::string::npos);
  EXPECT_NE(energy.find("<li class=\"flag warning\">"), std::string::npos);
  EXPECT_NE(energy.find("<li class=\"flag info\"><span class=\"level\">info</span> &lt;script&gt;alert(1)&lt;/script&gt;</li>"),
            std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(energy.find("<h3>Gloss Paint on Metal (0901)</h3><p>First paragraph.</p><p>Second &lt;paragraph&gt; &amp; more.</p>"),
            std::string::npos);
  EXPECT_NE(energy.find("<a class=\"file\" href=\"reports/energy/energy.json\">energy.json</a> machine-readable"),
            std::string::npos);
}

TEST(HtmlReport, InlinesSvgFiguresWithoutPrologAndWithTheirOwnIds) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  EXPECT_EQ(count(html, "<svg "), 2);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(html.find("<!DOCTYPE svg"), std::string::npos);
  EXPECT_EQ(html.find("made by hand"), std::string::npos);
  // Both plots define "clip": each inlined copy gets its own.
  EXPECT_NE(html.find("<clipPath id=\"fig1-clip\">"), std::string::npos);
  EXPECT_NE(html.find("clip-path=\"url(#fig1-clip)\""), std::string::npos);
  EXPECT_NE(html.find("<clipPath id=\"fig2-clip\">"), std::string::npos);
  EXPECT_NE(html.find("clip-path=\"url(#fig2-clip)\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"clip\""), std::string::npos);
  EXPECT_NE(html.find("Directional albedo against theta_i <a class=\"file\" href=\"reports/energy/albedo_0901_G.svg\">"),
            std::string::npos);
}

TEST(HtmlReport, ShowsPngFiguresByRelativeEncodedPath) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  EXPECT_NE(html.find("<img src=\"reports/catalog/contact%20sheet.png\" alt=\"All materials\" width=\"300\" height=\"120\">"),
            std::string::npos);
}

TEST(HtmlReport, PreviewsATableFromItsCsvAndLinksTheWholeFile) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  const std::string table = between(html, "<figure class=\"tbl\">", "</figure>");
  ASSERT_FALSE(table.empty());
  EXPECT_NE(table.find("<thead><tr><th>material</th><th>channel</th><th>theta_i</th><th>albedo</th><th>note</th></tr></thead>"),
            std::string::npos);
  EXPECT_EQ(count(table, "<tr>"), 1 + 5);  // the header and preview_rows rows
  EXPECT_NE(table.find("<td>quoted, with &lt;tag&gt; &amp; &quot;quotes&quot;</td>"), std::string::npos) << table;
  EXPECT_NE(table.find("<td class=\"n\">0.510000</td>"), std::string::npos);
  EXPECT_NE(table.find("Albedo per angle (first 5 of 30 rows) <a class=\"file\" href=\"reports/energy/energy.csv\">energy.csv</a>"),
            std::string::npos);
}

TEST(HtmlReport, WarnsVisiblyInsteadOfBreaking) {
  SyntheticRun run;
  std::string html;
  ASSERT_NO_THROW(html = page_of(run.dir));
  for (const char* w : {"reports/stability/summary.json is not valid JSON.",
                        "reports/sweep/summary.json does not follow the report convention: title: expected a string.",
                        "reports/brdf/summary.json is missing.", "reports/catalog/missing.png is missing.",
                        "reports/catalog/also-missing.svg is missing.",
                        "reports/catalog: figure &#39;../energy/energy.csv&#39; is not a file in the report&#39;s folder.",
                        "reports/catalog/gone.csv is missing.", "reports/catalog/gone.json is missing."})
    EXPECT_NE(html.find("<div class=\"warn\" role=\"note\"><b>Warning</b> " + std::string(w) + "</div>"), std::string::npos)
        << w;
  EXPECT_NE(html.find("8 warnings on this page"), std::string::npos);
  // What could not be shown has no broken reference on the page.
  EXPECT_EQ(html.find("reports/catalog/missing.png\""), std::string::npos);
  EXPECT_EQ(html.find("reports/catalog/also-missing.svg\""), std::string::npos);
  EXPECT_EQ(html.find("href=\"reports/catalog/gone.json\""), std::string::npos);
}

TEST(HtmlReport, ReportsComeInKindOrderThenByName) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  std::vector<std::string> folders = {"zeta", "catalog", "brdf", "sweep", "energy", "stability"};
  const std::vector<std::string>& kinds = report_kinds();
  const auto rank = [&](const std::string& f) { return std::find(kinds.begin(), kinds.end(), f) - kinds.begin(); };
  std::sort(folders.begin(), folders.end(), [&](auto& a, auto& b) { return std::pair(rank(a), a) < std::pair(rank(b), b); });
  EXPECT_EQ(folders.back(), "zeta");
  size_t last = 0;
  for (const std::string& f : folders) {
    const size_t at = html.find("<section id=\"report-" + f + "\"");
    ASSERT_NE(at, std::string::npos) << f;
    EXPECT_GT(at, last) << f;
    last = at;
  }
}

TEST(HtmlReport, ContentsLinkToEveryPartAndTagsBalance) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  EXPECT_EQ(unbalanced_tag(html), "");
  for (const char* t : {"html", "head", "body", "main", "nav", "header", "footer"}) {
    EXPECT_EQ(count(html, "<" + std::string(t) + ">") + count(html, "<" + std::string(t) + " "), 1) << t;
    EXPECT_EQ(count(html, "</" + std::string(t) + ">"), 1) << t;
  }
  EXPECT_EQ(count(html, "<section"), count(html, "</section>"));
  const std::string toc = between(html, "<nav class=\"toc\"", "</nav>");
  std::set<std::string> links;
  const std::regex link("href=\"#([^\"]+)\"");
  for (std::sregex_iterator it(toc.begin(), toc.end(), link), end; it != end; ++it)
    links.insert((*it)[1].str());
  for (const char* must : {"run", "renders", "report-energy", "report-energy-gloss-paint-on-metal-0901", "report-zeta"})
    EXPECT_TRUE(links.count(must)) << must;
  for (const std::string& l : links) EXPECT_EQ(count(html, "id=\"" + l + "\""), 1) << l;
  EXPECT_NE(toc.find("Grazing-angle energy <span class=\"count error\">1 error</span> <span class=\"count warning\">1 warning</span>"),
            std::string::npos);
}

TEST(HtmlReport, HasNoScriptsAndNoExternalReferences) {
  SyntheticRun run;
  const std::string html = page_of(run.dir);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link rel=\"stylesheet\""), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("@font-face"), std::string::npos);
  const std::regex reference("(?:src|href)=\"([^\"]*)\"");
  for (std::sregex_iterator it(html.begin(), html.end(), reference), end; it != end; ++it) {
    const std::string target = (*it)[1].str();
    EXPECT_EQ(target.find(':'), std::string::npos) << target;  // a path or an anchor: no scheme
  }
}

TEST(HtmlReport, ShowsTheShardManifestsOfARunNotMergedYet) {
  SyntheticRun run;
  std::filesystem::remove(run.dir + "/manifest.json");
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json m = {{"job", "html-test"}, {"run_id", "run-1"}, {"shard", std::to_string(i) + "/2"},
                              {"seconds", 1.25}, {"ok", i == 0},
                              {"artifacts", {{{"kind", "tile"}, {"label", "tile furnace #" + std::to_string(i)},
                                              {"status", i == 0 ? "done" : "failed"}, {"error", "disk <full>"}}}}};
    run.write("manifest.shard-" + std::to_string(i) + "-of-2.json", m.dump());
  }
  const std::string html = page_of(run.dir);
  EXPECT_NE(html.find("A sharded run, not merged yet"), std::string::npos);
  const size_t s0 = html.find("<h3>Shard 0/2</h3>"), s1 = html.find("<h3>Shard 1/2</h3>");
  ASSERT_NE(s0, std::string::npos);
  ASSERT_NE(s1, std::string::npos);
  EXPECT_LT(s0, s1);
  EXPECT_NE(html.find("<b>tile furnace #1</b>: <span class=\"error\">disk &lt;full&gt;</span>"), std::string::npos);
  EXPECT_NE(html.find("2.50 s (shards, summed)"), std::string::npos);
  EXPECT_NE(html.find("The images appear once the shards are merged."), std::string::npos);
  EXPECT_EQ(unbalanced_tag(html), "");
}

TEST(HtmlReport, AnEmptyRunFolderStillGivesAPage) {
  test::TempDir d("html");
  const std::string dir = d.path + "/results/nothing/run-0";
  std::filesystem::create_directories(dir);
  const std::string html = page_of(dir);
  EXPECT_NE(html.find("<h1>nothing</h1>"), std::string::npos);
  EXPECT_NE(html.find("No manifest.json in"), std::string::npos);
  EXPECT_NE(html.find("No images in this run."), std::string::npos);
  EXPECT_NE(html.find("This run has no reports."), std::string::npos);
  EXPECT_NE(html.find("<span class=\"badge unknown\">unknown</span>"), std::string::npos);
  EXPECT_EQ(unbalanced_tag(html), "");
}

TEST(HtmlReport, AMalformedManifestIsAWarning) {
  SyntheticRun run;
  run.write("manifest.json", "{\"artifacts\": 3}");
  const std::string html = page_of(run.dir);
  EXPECT_NE(html.find("manifest.json is not a valid manifest."), std::string::npos);
  EXPECT_EQ(unbalanced_tag(html), "");
}

TEST(HtmlReport, APageThatCannotBeWrittenIsAnErrorSaid) {
  test::TempDir d("html");
  const std::string not_a_folder = d.path + "/file";
  test::write_bytes(not_a_folder, "x");
  EXPECT_THROW(write_html_report(not_a_folder), std::runtime_error);
  std::ostringstream err;
  EXPECT_FALSE(write_html_report_or_warn(not_a_folder, err));
  EXPECT_NE(err.str().find("nefbm: report.html: "), std::string::npos) << err.str();
  SyntheticRun run;
  EXPECT_TRUE(write_html_report_or_warn(run.dir, err));
  EXPECT_TRUE(std::filesystem::exists(run.dir + "/report.html"));
}

// The real binary: run writes the page, a shard does not, merge does; a page
// that cannot be written makes the exit status 1 and leaves the rest.
TEST(HtmlReport, RunAndMergeWriteThePage) {
  test::TempDir d("html");
  const std::string job = d.path + "/job.yaml", results = d.path + "/results";
  test::write_bytes(job, "job: page\nmaterials:\n  - id: \"0221\"\n    resolution: 12x12x24\nscenes:\n  - scene: " +
                             std::string(NEFBM_SOURCE_DIR) + "/configs/scenes/furnace.yaml\n    spp: 2\n    tile: 32\n");
  const std::string flags = "--results " + results + " run " + job + " --threads 2 --run-id ";
  auto r = test::run_nefbm(flags + "whole");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = read_bytes(results + "/page/whole/report.html");
  EXPECT_NE(page.find("<img src=\"furnace/preview.png\""), std::string::npos);
  EXPECT_NE(page.find("<span class=\"badge ok\">ok</span>"), std::string::npos);

  for (const char* shard : {"0/2", "1/2"}) {
    r = test::run_nefbm(flags + "sharded --shard " + shard);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(results + "/page/sharded/report.html"));
  r = test::run_nefbm("merge " + results + "/page/sharded");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_bytes(results + "/page/sharded/report.html").find("<img src=\"furnace/preview.png\""), std::string::npos);

  std::filesystem::create_directories(results + "/page/blocked/report.html/in-the-way");
  r = test::run_nefbm(flags + "blocked");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nefbm: report.html: "), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(results + "/page/blocked/manifest.json"));
  EXPECT_TRUE(std::filesystem::exists(results + "/page/blocked/furnace/preview.png"));
}

}  // namespace nefbm
