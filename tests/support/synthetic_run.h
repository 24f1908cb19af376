#pragma once
// A run folder made by hand for report.html tests: a manifest (a failed
// table, a failed merge, a merge with its preview), reports following the
// convention of pipeline/reports/report_summary.h (SVG and PNG figures, CSV tables,
// data files) with text full of < & " characters, and the pieces that go
// wrong: a malformed summary.json, one breaking the convention, a report
// folder without one, a missing figure, table and data file.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "image/png_file.h"
#include "support/temp_files.h"

namespace nefbm::test {

struct SyntheticRun : TempDir {
  std::string dir;  // the run folder, <results>/html-test/run-1

  SyntheticRun() : TempDir("html_run"), dir(path + "/results/html-test/run-1") {
    write_manifest();
    write_renders();
    write_energy_report();
    write_catalog_report();
    write("reports/stability/summary.json", "{\"kind\": \"stability\", \"title\": ");  // cut short
    write("reports/sweep/summary.json", R"({"kind": "sweep", "title": 5})");        // title not a string
    std::filesystem::create_directories(dir + "/reports/brdf");                     // no summary.json
    write("reports/zeta/summary.json", R"({"title": "A report of a kind to come", "summary": ["Later than the known kinds."]})");
  }

  void write(const std::string& rel, const std::string& bytes) const {
    const std::filesystem::path p = dir + "/" + rel;
    std::filesystem::create_directories(p.parent_path());
    write_bytes(p.string(), bytes);
  }

  // A colourful w x h PNG: a gradient, so that it is visibly there.
  void png(const std::string& rel, int w, int h) const {
    std::filesystem::create_directories(std::filesystem::path(dir + "/" + rel).parent_path());
    Image img(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        auto p = img.at(x, y);
        p[0] = 2.0f * x / w, p[1] = 2.0f * y / h, p[2] = 0.3f;
      }
    write_png_preview(dir + "/" + rel, img);
  }

  // A plot as a report writes it: XML prolog, doctype, comment, a clip path
  // by id (which every inlined copy shares unless prefixed).
  static std::string svg(const std::string& colour) {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" \"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
           "<!-- made by hand -->\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"480\" height=\"240\" viewBox=\"0 0 480 240\">"
           "<defs><clipPath id=\"clip\"><rect x=\"40\" y=\"10\" width=\"420\" height=\"200\"/></clipPath></defs>"
           "<rect width=\"480\" height=\"240\" fill=\"#fff\"/>"
           "<rect x=\"40\" y=\"10\" width=\"420\" height=\"200\" fill=\"none\" stroke=\"#888\"/>"
           "<polyline clip-path=\"url(#clip)\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"3\" "
           "points=\"40,200 120,150 200,120 280,90 360,40 460,5\"/>"
           "<text x=\"240\" y=\"232\" text-anchor=\"middle\" font-size=\"12\">theta_i (deg) &lt; 90</text></svg>\n";
  }

 private:
  void write_manifest() const {
    using json = nlohmann::ordered_json;
    json a = json::array();
    const auto add = [&](const std::string& kind, const std::string& label, const std::string& status, json outputs,
                         const std::string& error = "") {
      json e = {{"id", a.size()}, {"kind", kind}, {"label", label}, {"key", "0123"}, {"inputs", json::array()},
                {"seconds", 0.5}, {"status", status}, {"outputs", outputs}};
      if (!error.empty()) e["error"] = error;
      a.push_back(e);
    };
    add("table", "table 0221 G 20x20x40", "done", json::array());
    add("table", "table 0901 B 32x32x64", "failed", json::array(), "material <0901> & \"broken\"");
    for (int i = 0; i < 3; ++i) add("tile", "tile furnace #" + std::to_string(i), "cached", json::array());
    add("tile", "tile standard-object #0", "skipped", json::array(), "needs table 0901 B 32x32x64, which failed");
    add("merge", "merge furnace", "done", {dir + "/furnace/image.exr", dir + "/furnace/preview.png"});
    add("merge", "merge standard-object", "skipped", json::array(), "needs tile <standard-object> #0, which skipped");
    add("report", "report energy", "done", json::array());
    const json m = {{"job", "html-test"}, {"job_file", "jobs/html <test>.yaml"}, {"run_id", "run-1"}, {"shard", "0/1"},
                    {"seconds", 12.5}, {"ok", false}, {"artifacts", a}};
    write("manifest.json", m.dump(1));
  }

  void write_renders() const {
    png("furnace/preview.png", 64, 48);
    write("furnace/image.exr", "not really an EXR");
  }

  void write_energy_report() const {
    std::string csv = "material,channel,theta_i,albedo,note\n";
    for (int i = 0; i < 30; ++i)
      csv += "0901,G," + std::to_string(3 * i) + "," + std::to_string(0.5 + 0.01 * i) + "," +
             (i == 0 ? "\"quoted, with <tag> & \"\"quotes\"\"\"" : "plain") + "\n";
    write("reports/energy/energy.csv", csv);
    write("reports/energy/energy.json", "[]");
    write("reports/energy/albedo_0901_G.svg", svg("#c0392b"));
    write("reports/energy/summary.json", R"json({
  "kind": "energy",
  "title": "Grazing-angle energy",
  "summary": ["Gloss Paint on Metal G exceeds albedo 1 from theta_i = 84 deg", "a < b & c \"d\""],
  "flags": [{"level": "error", "text": "albedo > 1 at <84 deg> & above"},
            {"level": "warning", "text": "table & model differ by 3%"},
            {"level": "info", "text": "<script>alert(1)</script>"}],
  "sections": [
    {"title": "Gloss Paint on Metal (0901)", "text": "First paragraph.\n\nSecond <paragraph> & more.",
     "figures": [{"file": "albedo_0901_G.svg", "caption": "Directional albedo against theta_i"}],
     "tables": [{"file": "energy.csv", "caption": "Albedo per angle", "preview_rows": 5}],
     "data": [{"file": "energy.json", "caption": "machine-readable"}]}
  ]
})json");
  }

  void write_catalog_report() const {
    png("reports/catalog/contact sheet.png", 300, 120);
    write("reports/catalog/plot.svg", svg("#2471a3"));
    write("reports/catalog/summary.json", R"json({
  "kind": "catalog",
  "title": "Catalog",
  "summary": ["Every material on the standard object."],
  "sections": [
    {"title": "Contact sheet", "figures": [{"file": "contact sheet.png", "caption": "All materials"},
                                           {"file": "missing.png", "caption": "Not there"}]},
    {"title": "Plots", "figures": [{"file": "plot.svg"}, {"file": "also-missing.svg"}, {"file": "../energy/energy.csv"}],
     "tables": [{"file": "gone.csv"}],
     "data": [{"file": "gone.json"}]}
  ]
})json");
  }
};

}  // namespace nefbm::test
