#include "reports/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/png_file.h"
#include "io/atomic_file.h"
#include "job_spec.h"
#include "reports/csv.h"
#include "reports/json_members.h"
#include "reports/markup_escape.h"
#include "reports/report_summary.h"
#include "reports/run_folder.h"
#include "reports/run_manifest.h"
#include "reports/svg_inline.h"
#include "reports/xy_plot.h"
#include "run_history.h"
#include "text_format.h"
#include "util/ascii_case.h"
#include "util/error.h"

namespace nefbm {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Escaped text as paragraphs: a blank line separates two.
std::string paragraphs(const std::string& text) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find("\n\n", start);
    if (end == std::string::npos) end = text.size();
    const std::string p = text.substr(start, end - start);
    if (p.find_first_not_of(" \t\r\n") != std::string::npos) out += "<p>" + html_escape(p) + "</p>";
    start = end + 2;
  }
  return out;
}

std::string seconds_text(double s) {
  char buf[64];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.2f s", s);
  else {
    const long whole = std::lround(s);  // one rounding for both forms: 94.9 s is 95 s, 1 min 35 s
    std::snprintf(buf, sizeof buf, "%ld s (%ld min %02ld s)", whole, whole / 60, whole % 60);
  }
  return buf;
}

// Sorts names by their place in `order` (unlisted ones after), then by name.
void sort_by_order(std::vector<std::string>& names, const std::vector<std::string>& order) {
  const auto rank = [&](const std::string& s) { return std::find(order.begin(), order.end(), s) - order.begin(); };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return std::pair(rank(a), a) < std::pair(rank(b), b);
  });
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// What the page gathers besides its body: unique anchors, the table of
// contents and the count of warnings shown.
class Page {
 public:
  // A unique id attribute made of the letters and digits of `base`.
  std::string anchor(std::string_view base) {
    std::string a;
    for (char c : ascii_lower(std::string(base))) {
      const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
      if (word) a += c;
      else if (!a.empty() && a.back() != '-') a += '-';
    }
    while (!a.empty() && a.back() == '-') a.pop_back();
    if (a.empty()) a = "part";
    std::string unique = a;
    for (int n = 2; !anchors_.insert(unique).second; ++n) unique = a + "-" + std::to_string(n);
    return unique;
  }

  // level 1: a part of the page; level 2: a section within the last part.
  void contents(int level, const std::string& anchor, const std::string& title_html) {
    toc_.push_back({level, anchor, title_html});
  }

  // A visible warning in place of what could not be shown.
  std::string warning(const std::string& text) {
    ++warnings_;
    return "<div class=\"warn\" role=\"note\"><b>Warning</b> " + html_escape(text) + "</div>";
  }

  int warnings() const { return warnings_; }
  int next_figure() { return ++figures_; }

  std::string toc_html() const {
    std::string out = "<nav class=\"toc\" aria-label=\"Contents\"><h2>Contents</h2><ol>";
    bool nested = false;
    for (size_t i = 0; i < toc_.size(); ++i) {
      const Entry& e = toc_[i];
      const std::string link = "<a href=\"#" + e.anchor + "\">" + e.title_html + "</a>";
      if (e.level == 1) {
        if (nested) out += "</ol>";
        if (i > 0) out += "</li>";
        out += "<li>" + link;
        nested = false;
      } else {
        if (!nested) out += "<ol>";
        out += "<li>" + link + "</li>";
        nested = true;
      }
    }
    if (nested) out += "</ol>";
    if (!toc_.empty()) out += "</li>";
    return out + "</ol></nav>";
  }

 private:
  struct Entry {
    int level;
    std::string anchor, title_html;
  };
  std::vector<Entry> toc_;
  std::set<std::string> anchors_;
  int warnings_ = 0, figures_ = 0;
};

// Artifact counts: a row a kind (in pipeline order), a column a status.
std::string artifact_counts(const json& artifacts) {
  std::map<std::string, std::map<std::string, int>> counts;
  std::map<std::string, double> seconds;
  std::set<std::string> status_set;
  for (const json& a : artifacts) {
    const std::string kind = text_of(a, "kind"), status = text_of(a, "status");
    ++counts[kind][status];
    status_set.insert(status);
    seconds[kind] += number_of(a, "seconds");
  }
  std::vector<std::string> kinds, statuses(status_set.begin(), status_set.end());
  for (const auto& [k, by] : counts) kinds.push_back(k);
  sort_by_order(kinds, {"table", "alias", "bvh", "tile", "merge", "report"});
  sort_by_order(statuses, {"done", "cached", "failed", "skipped", "pending"});
  std::string out = "<table class=\"counts\"><thead><tr><th>Artifacts</th>";
  for (const std::string& s : statuses) out += "<th class=\"n\">" + html_escape(s) + "</th>";
  out += "<th class=\"n\">seconds of work</th></tr></thead><tbody>";
  for (const std::string& k : kinds) {
    out += "<tr><th>" + html_escape(k) + "</th>";
    for (const std::string& s : statuses) {
      const int n = counts[k].count(s) ? counts[k][s] : 0;
      const bool bad = n > 0 && (s == "failed" || s == "skipped");
      out += std::string("<td class=\"n") + (bad ? " bad" : "") + "\">" + (n ? std::to_string(n) : "") + "</td>";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", seconds[k]);
    out += "<td class=\"n\">" + std::string(buf) + "</td></tr>";
  }
  return out + "</tbody></table>";
}

// Every failed artifact with its error.
std::string failures(const json& artifacts) {
  std::string items;
  for (const json& a : artifacts)
    if (text_of(a, "status") == "failed")
      items += "<li><b>" + html_escape(text_of(a, "label")) + "</b>: <span class=\"error\">" + html_escape(text_of(a, "error")) +
               "</span></li>";
  return items.empty() ? "" : "<h3>Failed</h3><ul class=\"failures\">" + items + "</ul>";
}

std::string status_badge(const std::string& status) {
  const bool known = status == "ok" || status == "failed" || status == "skipped" || status == "pending";
  const std::string cls = known ? status : "unknown";
  return "<span class=\"badge " + cls + "\">" + html_escape(status) + "</span>";
}

// One manifest: its facts, counts and failures.
std::string manifest_block(const Manifest& m) {
  const json& j = m.j;
  std::string out = "<dl class=\"facts\">";
  const auto fact = [&](const std::string& name, const std::string& html) {
    out += "<dt>" + name + "</dt><dd>" + html + "</dd>";
  };
  fact("Job", html_escape(text_of(j, "job")) + " <span class=\"muted\">" + html_escape(text_of(j, "job_file")) + "</span>");
  fact("Run id", html_escape(text_of(j, "run_id")));
  if (text_of(j, "shard") != "0/1") fact("Shard", html_escape(text_of(j, "shard")));
  fact("Written", html_escape(m.written) + " <span class=\"muted\">" + html_escape(m.file) + "</span>");
  fact("Time", html_escape(seconds_text(number_of(j, "seconds"))));
  fact("Result", status_badge(true_at(j, "ok") ? "ok" : "failed"));
  out += "</dl>";
  return out + artifact_counts(j["artifacts"]) + failures(j["artifacts"]);
}

std::string run_section(const std::vector<Manifest>& ms, const std::string& problems, const std::string& run_dir,
                        Page& page) {
  const std::string id = page.anchor("run");
  page.contents(1, id, "Run");
  std::string out = "<section id=\"" + id + "\" class=\"card\"><h2>Run</h2>" + problems;
  const bool sharded = is_sharded(ms);
  if (sharded)
    out += "<p class=\"note\">A sharded run, not merged yet: <code>nefbm merge " + html_escape(run_dir) +
           "</code> assembles its images. One block a shard manifest.</p>";
  for (const Manifest& m : ms) {
    if (sharded) out += "<h3>Shard " + html_escape(text_of(m.j, "shard")) + "</h3>";
    out += manifest_block(m);
  }
  return out + "</section>";
}

// A PNG as <img> (its size as attributes, so the layout does not jump), or
// nothing when the file is missing or not a PNG. `rel`: from the run folder.
std::optional<std::string> png_img(const fs::path& dir, const std::string& rel, const std::string& alt) {
  const std::optional<PngSize> size = read_png_size((dir / rel).string());
  if (!size) return std::nullopt;
  const bool small = size->width < 256;  // shown larger than it is: keep its pixels sharp
  return "<img src=\"" + url_path(rel) + "\" alt=\"" + html_escape(alt) + "\" width=\"" + std::to_string(size->width) +
         "\" height=\"" + std::to_string(size->height) + "\"" + (small ? " class=\"pixelated\"" : "") + ">";
}

std::string missing_png(const fs::path& dir, const std::string& rel) {
  return rel + (fs::exists(dir / rel) ? " is not a PNG file." : " is missing.");
}

// One merge: its preview linking the full-size PNG, and a link to its EXR.
std::string render_card(const fs::path& dir, const json& a, Page& page) {
  std::string title = text_of(a, "label");
  if (title.rfind("merge ", 0) == 0) title = title.substr(6);
  const std::string status = text_of(a, "status");
  std::string out = "<figure class=\"render\">";
  if (status != "done" && status != "cached") {
    out += "<div class=\"missing\">" + status_badge(status.empty() ? "unknown" : status) + " <span class=\"error\">" +
           html_escape(text_of(a, "error")) + "</span></div>";
    return out + "<figcaption><b>" + html_escape(title) + "</b></figcaption></figure>";
  }
  std::optional<std::string> exr, preview;
  const auto outputs = a.find("outputs");
  if (outputs != a.end() && outputs->is_array())
    for (const json& o : *outputs) {
      if (!o.is_string()) continue;
      const std::string path = o.get<std::string>();
      if (ends_with(path, ".exr")) exr = inside_run(dir, path);
      if (ends_with(path, ".png")) preview = inside_run(dir, path);
    }
  const std::optional<std::string> img = preview ? png_img(dir, *preview, title) : std::nullopt;
  if (img)
    out += "<a href=\"" + url_path(*preview) + "\">" + *img + "</a>";
  else
    out += page.warning(preview ? missing_png(dir, *preview) : title + ": the manifest names no preview.png in the run folder.");
  out += "<figcaption><b>" + html_escape(title) + "</b>";
  if (exr) out += " <a class=\"file\" href=\"" + url_path(*exr) + "\">image.exr</a>";
  return out + "</figcaption></figure>";
}

std::string renders_section(const fs::path& dir, const std::vector<Manifest>& ms, Page& page) {
  const std::string id = page.anchor("renders");
  page.contents(1, id, "Renders");
  std::string cards;
  int n = 0;
  if (ms.size() == 1 && ms[0].file == "manifest.json")
    for (const json& a : ms[0].j["artifacts"])
      if (text_of(a, "kind") == "merge") {
        cards += render_card(dir, a, page);
        ++n;
      }
  std::string out = "<section id=\"" + id + "\" class=\"card\"><h2>Renders</h2>";
  const bool sharded = is_sharded(ms);
  if (n == 0)
    return out + "<p class=\"muted\">" + (sharded ? "The images appear once the shards are merged." : "No images in this run.") +
           "</p></section>";
  // Many images (a catalog, a sweep): smaller tiles, more to a row.
  return out + "<div class=\"renders" + (n > 6 ? " many" : "") + "\">" + cards + "</div></section>";
}

std::string caption_html(const json& e, const std::string& rel, const std::string& extra = "") {
  const std::string caption = text_of(e, "caption");
  return "<figcaption>" + html_escape(caption) + extra + " <a class=\"file\" href=\"" + url_path(rel) + "\">" +
         html_escape(text_of(e, "file")) + "</a></figcaption>";
}

// A figure: SVG inlined, PNG as <img>; a warning when it cannot be shown.
std::string figure(const fs::path& dir, const std::string& report_rel, const json& f, Page& page) {
  const std::string file = text_of(f, "file"), rel = report_rel + "/" + file;
  if (!inside_report(file)) return page.warning(report_rel + ": figure '" + file + "' is not a file in the report's folder.");
  const std::string ext = ascii_lower(fs::path(file).extension().string());
  if (ext == ".png") {
    const std::optional<std::string> img = png_img(dir, rel, text_of(f, "caption"));
    return img ? "<figure class=\"fig\">" + *img + caption_html(f, rel) + "</figure>" : page.warning(missing_png(dir, rel));
  }
  if (ext != ".svg") return page.warning(rel + ": a figure is SVG or PNG.");
  const std::optional<std::string> text = read_file_if_present(dir / rel);
  if (!text) return page.warning(rel + " is missing.");
  const std::optional<std::string> svg = svg_element(*text);
  if (!svg) return page.warning(rel + " holds no <svg> element.");
  const std::string prefix = "fig" + std::to_string(page.next_figure()) + "-";
  return "<figure class=\"fig\"><div class=\"svg\">" + prefix_ids(*svg, prefix) + "</div>" + caption_html(f, rel) + "</figure>";
}

// A number, right-aligned in a table; an id such as 0221 is not one.
bool is_number(const std::string& s) {
  if (s.empty() || (s.size() > 1 && s[0] == '0' && s[1] >= '0' && s[1] <= '9')) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// A CSV table: its header and first preview_rows rows, linking the whole file.
std::string table(const fs::path& dir, const std::string& report_rel, const json& t, Page& page) {
  const std::string file = text_of(t, "file"), rel = report_rel + "/" + file;
  if (!inside_report(file)) return page.warning(report_rel + ": table '" + file + "' is not a file in the report's folder.");
  const std::optional<std::string> text = read_file_if_present(dir / rel);
  if (!text) return page.warning(rel + " is missing.");
  const std::vector<std::vector<std::string>> rows = parse_csv(*text);
  if (rows.empty()) return page.warning(rel + " is empty.");
  const size_t data_rows = rows.size() - 1, shown = std::min<size_t>(data_rows, t.value("preview_rows", 20));
  std::string out = "<figure class=\"tbl\"><div class=\"scroll\"><table><thead><tr>";
  for (const std::string& h : rows[0]) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr></thead><tbody>";
  for (size_t r = 1; r <= shown; ++r) {
    out += "<tr>";
    for (const std::string& c : rows[r]) out += std::string(is_number(c) ? "<td class=\"n\">" : "<td>") + html_escape(c) + "</td>";
    out += "</tr>";
  }
  out += "</tbody></table></div>";
  const std::string extent = shown == data_rows ? " (all " + std::to_string(data_rows) + " rows)"
                                                : " (first " + std::to_string(shown) + " of " + std::to_string(data_rows) + " rows)";
  return out + caption_html(t, rel, extent) + "</figure>";
}

// Links to a section's data files, then a warning for each one missing.
std::string data_links(const fs::path& dir, const std::string& report_rel, const json& data, Page& page) {
  std::string links, missing;
  for (const json& d : data) {
    const std::string file = text_of(d, "file"), rel = report_rel + "/" + file;
    if (!inside_report(file) || !fs::exists(dir / rel)) {
      missing += page.warning(rel + " is missing.");
      continue;
    }
    const std::string caption = text_of(d, "caption");
    links += "<li><a class=\"file\" href=\"" + url_path(rel) + "\">" + html_escape(file) + "</a>" +
             (caption.empty() ? "" : " " + html_escape(caption)) + "</li>";
  }
  return (links.empty() ? "" : "<ul class=\"data\">" + links + "</ul>") + missing;
}

std::string flags_html(const json& flags) {
  std::string out;
  for (const json& f : flags) {
    const std::string level = text_of(f, "level");
    const std::string cls = level == "error" || level == "warning" ? level : "info";
    out += "<li class=\"flag " + cls + "\"><span class=\"level\">" + html_escape(level) + "</span> " + html_escape(text_of(f, "text")) +
           "</li>";
  }
  return out.empty() ? "" : "<ul class=\"flags\">" + out + "</ul>";
}

// The table of contents entry of a report: its title and its flag counts.
std::string toc_title(const std::string& title, const json& flags) {
  int errors = 0, warnings = 0;
  for (const json& f : flags) {
    errors += text_of(f, "level") == "error";
    warnings += text_of(f, "level") == "warning";
  }
  std::string out = html_escape(title);
  if (errors) out += " <span class=\"count error\">" + std::to_string(errors) + (errors == 1 ? " error" : " errors") + "</span>";
  if (warnings) out += " <span class=\"count warning\">" + std::to_string(warnings) + (warnings == 1 ? " warning" : " warnings") + "</span>";
  return out;
}

// One report folder: its summary.json rendered, or a warning saying why not.
std::string report_block(const fs::path& dir, const std::string& folder, Page& page) {
  const std::string rel = "reports/" + folder, id = page.anchor("report-" + folder);
  const std::string head = "<section id=\"" + id + "\" class=\"card report\">";
  const std::optional<std::string> text = read_file_if_present(dir / rel / "summary.json");
  std::string problem;
  json s;
  if (!text) {
    problem = rel + "/summary.json is missing.";
  } else {
    s = json::parse(*text, nullptr, false);
    if (s.is_discarded()) problem = rel + "/summary.json is not valid JSON.";
    else if (auto p = summary_problem(s)) problem = rel + "/summary.json does not follow the report convention: " + *p + ".";
  }
  if (!problem.empty()) {
    page.contents(1, id, html_escape(folder) + " <span class=\"count warning\">unreadable</span>");
    return head + "<h2>" + html_escape(folder) + "</h2>" + page.warning(problem) + "</section>";
  }
  const std::string title = s.contains("title") ? s["title"].get<std::string>() : folder;
  const std::string kind = s.contains("kind") ? s["kind"].get<std::string>() : folder;
  page.contents(1, id, toc_title(title, member(s, "flags")));
  std::string out = head + "<h2>" + html_escape(title) + " <span class=\"kind\">" + html_escape(kind) + "</span></h2>";
  std::string lines;
  for (const json& l : member(s, "summary")) lines += "<li>" + html_escape(l.get<std::string>()) + "</li>";
  if (!lines.empty()) out += "<ul class=\"summary\">" + lines + "</ul>";
  out += flags_html(member(s, "flags"));
  for (const json& sec : member(s, "sections")) {
    const std::string sec_title = text_of(sec, "title");
    out += "<section class=\"part\"";
    if (!sec_title.empty()) {
      const std::string sec_id = page.anchor(id + "-" + sec_title);
      page.contents(2, sec_id, html_escape(sec_title));
      out += " id=\"" + sec_id + "\"><h3>" + html_escape(sec_title) + "</h3>";
    } else {
      out += ">";
    }
    out += paragraphs(text_of(sec, "text"));
    for (const json& f : member(sec, "figures")) out += figure(dir, rel, f, page);
    for (const json& t : member(sec, "tables")) out += table(dir, rel, t, page);
    out += data_links(dir, rel, member(sec, "data"), page);
    out += "</section>";
  }
  return out + "</section>";
}

// The report folders under reports/, in report_kinds() order, then by name.
std::vector<std::string> report_folders(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "reports", ec))
    if (e.is_directory(ec)) names.push_back(e.path().filename().string());
  sort_by_order(names, report_kinds());
  return names;
}

std::string reports_html(const fs::path& dir, Page& page) {
  std::string out;
  for (const std::string& folder : report_folders(dir)) out += report_block(dir, folder, page);
  if (!out.empty()) return out;
  const std::string id = page.anchor("reports");
  page.contents(1, id, "Reports");
  return "<section id=\"" + id + "\" class=\"card\"><h2>Reports</h2><p class=\"muted\">This run has no reports.</p></section>";
}

// compare/comparison.json's image key as its files are named: scene, or scene_point.
std::string compare_stem(const json& image) {
  const std::string point = text_of(image, "point");
  return text_of(image, "scene") + (point.empty() ? "" : "_" + point);
}

// A cell's image from the run folder, or a dash where it is missing.
std::string cell_img(const fs::path& dir, const std::string& rel, const std::string& alt) {
  const std::optional<std::string> img = png_img(dir, rel, alt);
  return img ? "<a href=\"" + url_path(rel) + "\">" + *img + "</a>" : "<span class=\"muted\">-</span>";
}

// "Changes since <run id>": the run's comparison with its baseline
// (compare_to, pipeline/run_compare.h), first on the page; "" without one.
std::string changes_section(const fs::path& dir, Page& page) {
  const std::optional<std::string> text = read_file_if_present(dir / "compare" / "comparison.json");
  if (!text) return "";
  const json c = json::parse(*text, nullptr, false);
  const std::string baseline = c.is_object() ? text_of(c, "baseline") : "";
  const std::string title = baseline.empty() ? "Changes" : "Changes since " + baseline;
  const std::string id = page.anchor("changes");
  page.contents(1, id, html_escape(title));
  std::string out = "<section id=\"" + id + "\" class=\"card changes\"><h2>" + html_escape(title) + "</h2>";
  if (c.is_discarded() || !c.is_object()) return out + page.warning("compare/comparison.json is not valid JSON.") + "</section>";
  if (baseline.empty()) return out + "<p class=\"muted\">" + html_escape(text_of(c, "note")) + "</p></section>";
  const bool changed = true_at(c, "changed");
  out += "<p class=\"verdict\">" + status_badge(changed ? "failed" : "ok") + " " +
         (changed ? "Changed beyond noise." : "No change beyond noise.") + "</p>";
  if (true_at(c, "reproducibility_failure"))
    out += "<p class=\"note\"><b>Reproducibility failure:</b> the inputs, the build and the settings are the same, yet "
           "the results changed.</p>";
  if (!true_at(c, "same_build")) out += "<p class=\"note\">The two runs come from different builds.</p>";
  out += "<div class=\"scroll\"><table><thead><tr><th>image</th><th>verdict</th><th>|z| &gt; 4 (noise alone)</th>"
         "<th>mean luminance change</th><th>relMSE</th><th>" + html_escape(baseline) + "</th><th>this run</th><th>z</th></tr></thead><tbody>";
  for (const json& i : member(c, "images")) {
    const std::string point = text_of(i, "point"), key = text_of(i, "scene") + (point.empty() ? "" : "/" + point);
    const bool ch = true_at(i, "changed");
    char stats[160];
    std::snprintf(stats, sizeof stats, "<td>%.2e (%.1e)</td><td>%+.4g &plusmn; %.2g</td><td>%.3g</td>", number_of(i, "z_outlier_fraction"),
                  number_of(i, "expected_outlier_fraction"), number_of(i, "mean_change"), number_of(i, "mean_change_stderr"),
                  number_of(i, "relmse"));
    out += "<tr><td>" + html_escape(key) + "</td><td" + (ch ? " class=\"bad\"" : "") + ">" + (ch ? "changed" : "same") +
           (ch ? "<br><span class=\"muted\">" + html_escape(text_of(i, "reason")) + "</span>" : "") + "</td>" + stats +
           "<td>" + cell_img(dir, "compare/" + compare_stem(i) + ".a.png", key + " in " + baseline) + "</td><td>" +
           cell_img(dir, key + "/preview.png", key) + "</td><td class=\"zmap\">" + cell_img(dir, "compare/" + compare_stem(i) + ".z.png", key + " z-scores") +
           "</td></tr>";
  }
  out += "</tbody></table></div>";
  const auto list = [&](const char* key, const std::string& head, const auto& line) {
    const json& items = member(c, key);
    if (!items.is_array() || items.empty()) return;
    out += "<h3>" + head + "</h3><ul>";
    for (const json& e : items) out += "<li>" + line(e) + "</li>";
    out += "</ul>";
  };
  const auto plain = [](const json& e) { return html_escape(e.is_string() ? e.get<std::string>() : e.dump()); };
  list("materials", "Materials", [](const json& m) {
    return html_escape(text_of(m, "id") + " " + text_of(m, "channel") + " " + text_of(m, "field") + ": " + text_of(m, "a") + " → " + text_of(m, "b"));
  });
  list("inputs", "Inputs that differ", [](const json& d) {
    return html_escape(text_of(d, "kind") + " " + text_of(d, "name") + ": " + text_of(d, "a") + " → " + text_of(d, "b"));
  });
  json slower = json::array();
  for (const json& t : member(c, "timing"))
    if (true_at(t, "slower")) slower.push_back(t);
  if (!slower.empty()) {
    out += "<h3>Slower</h3><ul>";
    for (const json& t : slower)
      out += "<li>" + html_escape(text_of(t, "what")) + format(": %.4g → %.4g ", number_of(t, "a"), number_of(t, "b")) +
             html_escape(text_of(t, "unit")) + "</li>";
    out += "</ul>";
  }
  list("only_in_a", "Images only in " + html_escape(baseline), plain);
  list("only_in_b", "Images only in this run", plain);
  list("materials_only_in_a", "Materials only in " + html_escape(baseline), plain);
  list("materials_only_in_b", "Materials only in this run", plain);
  return out + "</section>";
}

// The job's runs so far (history.json beside the run folders, run_history.h):
// seconds and changes against each run's baseline, run by run; "" without a history.
std::string history_section(const fs::path& dir, Page& page) {
  std::vector<HistoryRow> rows;
  try {
    rows = read_run_history(dir.parent_path().string());
  } catch (const InputError& e) {
    const std::string id = page.anchor("history");
    page.contents(1, id, "History");
    return "<section id=\"" + id + "\" class=\"card\"><h2>History</h2>" + page.warning(e.what()) + "</section>";
  }
  if (rows.empty()) return "";
  const std::string id = page.anchor("history");
  page.contents(1, id, "History");
  Series seconds{.name = "seconds", .marks = Marks::line_points}, changes{.name = "changes", .marks = Marks::points};
  for (size_t i = 0; i < rows.size(); ++i) {
    seconds.x.push_back(static_cast<double>(i + 1));
    seconds.y.push_back(rows[i].seconds);
    if (rows[i].changes) {
      changes.x.push_back(static_cast<double>(i + 1));
      changes.y.push_back(*rows[i].changes);
    }
  }
  const auto plot = [&](const std::string& title, const std::string& y, Series s) {
    Plot p;
    p.title = title;
    p.x.label = "run (1 = " + rows.front().run_id + ", " + std::to_string(rows.size()) + " = " + rows.back().run_id + ")";
    p.x.tick_step = std::max(1.0, std::ceil(rows.size() / 10.0));  // whole runs
    p.y.label = y;
    p.series = {std::move(s)};
    p.width = 560;
    p.height = 300;
    const std::optional<std::string> svg = svg_element(svg_plot(p));
    return svg ? "<figure class=\"fig\"><div class=\"svg\">" + prefix_ids(*svg, page.anchor(title) + "-") + "</div></figure>" : "";
  };
  return "<section id=\"" + id + "\" class=\"card\"><h2>History</h2><p class=\"muted\">" + std::to_string(rows.size()) +
         " runs of this job (history.csv and history.json beside the run folders).</p>" +
         plot("Seconds per run", "seconds", seconds) + plot("Changes against each run's baseline", "images and material figures changed", changes) +
         "</section>";
}

const char* kStyle = R"css(
:root{--fg:#1f2933;--muted:#616e7c;--line:#dde2e8;--bg:#f3f5f7;--card:#fff;--accent:#1f5fa8;
--ok:#1a7f37;--ok-bg:#e3f4e8;--err:#b42318;--err-bg:#fdeceb;--warn:#8a5a00;--warn-bg:#fff4d6;--info:#1f5fa8;--info-bg:#e8f0fb}
*{box-sizing:border-box}
html{background:var(--bg)}
body{margin:0;color:var(--fg);font:15px/1.5 system-ui,-apple-system,"Segoe UI",Roboto,"Helvetica Neue",Arial,sans-serif}
a{color:var(--accent)}
code{font:13px/1.4 ui-monospace,"DejaVu Sans Mono",Menlo,Consolas,monospace;background:#eef1f4;padding:1px 4px;border-radius:3px}
header.top{background:#1f2933;color:#fff;padding:20px 0 18px}
header.top h1{margin:0;font-size:26px;font-weight:650;letter-spacing:.2px}
header.top .sub{margin:4px 0 0;color:#cbd2d9;font-size:14px}
header.top .sub span.sep{margin:0 8px;color:#7b8794}
div.wrap,main.wrap{max-width:1160px;margin:0 auto;padding:0 24px}
main.wrap{padding-top:20px;padding-bottom:40px}
section.card{background:var(--card);border:1px solid var(--line);border-radius:8px;padding:18px 22px;margin:0 0 20px}
h2{font-size:20px;margin:0 0 12px}
h3{font-size:16px;margin:18px 0 8px}
span.muted,p.muted{color:var(--muted)}
p.note{background:var(--info-bg);border-radius:6px;padding:8px 12px}
span.badge{display:inline-block;padding:1px 10px;border-radius:999px;font-size:13px;font-weight:600;vertical-align:1px}
span.badge.ok{background:var(--ok-bg);color:var(--ok)}
span.badge.failed,span.badge.skipped{background:var(--err-bg);color:var(--err)}
span.badge.unknown,span.badge.pending{background:#eceff2;color:var(--muted)}
header.top span.badge.ok{background:#2f9e55;color:#fff}
header.top span.badge.failed{background:#d64545;color:#fff}
nav.toc{background:var(--card);border:1px solid var(--line);border-radius:8px;padding:14px 22px;margin:0 0 20px}
nav.toc h2{font-size:15px;text-transform:uppercase;letter-spacing:.6px;color:var(--muted);margin:0 0 6px}
nav.toc ol{margin:0;padding-left:20px}
nav.toc ol ol{font-size:14px;padding-left:18px}
nav.toc a{text-decoration:none}
nav.toc a:hover{text-decoration:underline}
span.count{font-size:12px;font-weight:600;padding:0 6px;border-radius:999px;margin-left:4px}
span.count.error{background:var(--err-bg);color:var(--err)}
span.count.warning{background:var(--warn-bg);color:var(--warn)}
dl.facts{display:grid;grid-template-columns:max-content 1fr;gap:4px 18px;margin:0 0 14px}
dl.facts dt{color:var(--muted)}
dl.facts dd{margin:0}
table{border-collapse:collapse;font-size:13px}
th,td{border-bottom:1px solid var(--line);padding:4px 10px;text-align:left;vertical-align:top}
thead th{background:#f7f8fa;border-bottom:2px solid var(--line);font-weight:600;white-space:nowrap}
tbody tr:nth-child(even){background:#fafbfc}
td.n,th.n{text-align:right;font-variant-numeric:tabular-nums}
td.bad{color:var(--err);font-weight:600}
table.counts tbody th{font-weight:600}
ul.failures{padding-left:20px;margin:6px 0}
span.error{color:var(--err)}
div.renders{display:grid;grid-template-columns:repeat(auto-fill,minmax(320px,1fr));gap:16px}
div.renders.many{grid-template-columns:repeat(auto-fill,minmax(170px,1fr));gap:12px}
figure{margin:0}
figure.render{border:1px solid var(--line);border-radius:6px;padding:8px;background:#fafbfc}
figure.render img{display:block;width:100%;height:auto;max-height:520px;object-fit:contain;background:#111}
figure.render div.missing{display:flex;flex-wrap:wrap;align-items:center;justify-content:center;gap:6px;min-height:200px;padding:12px;text-align:center}
figcaption{font-size:13px;color:var(--muted);margin-top:6px;overflow-wrap:anywhere}
figcaption b{color:var(--fg)}
a.file{font:12px ui-monospace,"DejaVu Sans Mono",Menlo,Consolas,monospace;white-space:nowrap;margin-left:4px}
img.pixelated{image-rendering:pixelated}
section.report h2 span.kind{font-size:12px;font-weight:600;color:var(--muted);background:#eef1f4;padding:1px 8px;border-radius:999px;vertical-align:3px}
ul.summary{margin:0 0 12px;padding-left:20px}
ul.flags{list-style:none;margin:0 0 12px;padding:0}
li.flag{border-left:4px solid;border-radius:4px;padding:5px 10px;margin:0 0 6px}
li.flag .level{font-size:11px;font-weight:700;text-transform:uppercase;letter-spacing:.5px;margin-right:6px}
li.flag.error{border-color:var(--err);background:var(--err-bg)}
li.flag.error .level{color:var(--err)}
li.flag.warning{border-color:#d99a00;background:var(--warn-bg)}
li.flag.warning .level{color:var(--warn)}
li.flag.info{border-color:var(--info);background:var(--info-bg)}
li.flag.info .level{color:var(--info)}
section.part{border-top:1px solid var(--line);margin-top:16px;padding-top:4px}
figure.fig,figure.tbl{margin:12px 0 16px}
figure.fig div.svg svg{display:block;max-width:100%;height:auto}
figure.fig img{display:block;max-width:100%;height:auto}
div.scroll{overflow-x:auto;max-width:100%}
ul.data{padding-left:20px}
div.warn{background:var(--warn-bg);border:1px solid #f0d48a;border-left:4px solid #d99a00;border-radius:4px;padding:6px 10px;margin:8px 0;color:#5c3d00}
div.warn b{text-transform:uppercase;font-size:11px;letter-spacing:.5px;margin-right:6px}
section.changes td img{width:128px;height:auto}
section.changes td.zmap img{width:240px}
footer{color:var(--muted);font-size:12px;text-align:center;padding:0 0 28px}
)css";

std::string page_html(const fs::path& dir) {
  Page page;
  const RunManifests read = read_run_manifests(dir);
  const std::vector<Manifest>& manifests = read.manifests;
  std::string problems;
  for (const std::string& p : read.problems) problems += page.warning(p);
  const std::string changes = changes_section(dir, page);
  const std::string run = run_section(manifests, problems, dir.string(), page);
  const std::string history = history_section(dir, page);
  const std::string renders = renders_section(dir, manifests, page);
  const std::string reports = reports_html(dir, page);
  const RunOutcome o = run_outcome(dir, manifests);
  std::string sub = "run " + html_escape(o.run_id);
  if (!o.date.empty()) sub += "<span class=\"sep\">&middot;</span>" + html_escape(o.date);
  if (!manifests.empty())
    sub += "<span class=\"sep\">&middot;</span>" + html_escape(seconds_text(o.seconds)) + (o.sharded ? " (shards, summed)" : "");
  sub += "<span class=\"sep\">&middot;</span>" + status_badge(o.status);
  if (page.warnings())
    sub += "<span class=\"sep\">&middot;</span>" + std::to_string(page.warnings()) +
           (page.warnings() == 1 ? " warning" : " warnings") + " on this page";
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>" + html_escape(o.job) + " " + html_escape(o.run_id) + " - nefbm</title><style>" + kStyle + "</style></head>\n"
         "<body><header class=\"top\"><div class=\"wrap\"><h1>" + html_escape(o.job) + "</h1><p class=\"sub\">" + sub +
         "</p></div></header>\n<main class=\"wrap\">" + page.toc_html() + "\n" + changes + "\n" + run + "\n" + history + "\n" + renders + "\n" + reports +
         "\n</main><footer>Written by nefbm. Images, tables and data files are linked relative to this folder.</footer>"
         "</body></html>\n";
}

}  // namespace

void write_html_report(const std::string& run_dir) {
  write_file_atomically(run_dir + "/report.html", page_html(run_dir));
}

bool write_html_report_or_warn(const std::string& run_dir, std::ostream& err) {
  try {
    write_html_report(run_dir);
    return true;
  } catch (const std::exception& e) {
    err << "nefbm: report.html: " << e.what() << "\n";
    return false;
  }
}

}  // namespace nefbm
