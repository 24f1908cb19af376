#pragma once
// report.html: one page a run, for people, readable offline in a browser.
// First, for a job with compare_to, "Changes since <run id>"
// (compare/comparison.json: verdicts, both previews and the z-score map per
// image, material, input and cost changes). Then the run's outcome (manifest.json, or the shard manifests of a
// sharded run not merged yet): job, run id, date, seconds, ok or failed,
// artifact counts by kind and status, and every failed artifact with its
// error. Then the job's history (history.json beside the runs: seconds and
// changes run by run). Then the renders (each merge's preview.png, linking its image.exr),
// then every report of reports/<kind>/summary.json, in report_kinds() order
// and then by folder name: title, summary lines, flags, and sections with
// their SVG figures inlined, PNG figures, CSV tables previewed as HTML tables
// and links to data files. Inline CSS, no scripts, fonts or URLs; images and
// files are linked by paths relative to the run folder.

#include <iosfwd>
#include <string>

namespace nefbm {

// Writes <run_dir>/report.html atomically. What the run folder lacks or holds
// malformed (manifest, summary.json, figure, table) shows on the page as a
// visible warning, never as an exception; throws std::runtime_error only when
// the page cannot be written.
void write_html_report(const std::string& run_dir);

// write_html_report with a failure said on `err` ("nefbm: report.html: ...")
// instead of thrown, for the end of a run: returns whether the page was written.
bool write_html_report_or_warn(const std::string& run_dir, std::ostream& err);

}  // namespace nefbm
