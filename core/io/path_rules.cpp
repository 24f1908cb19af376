#include "io/path_rules.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace nefbm {

namespace fs = std::filesystem;

namespace {

// weakly_canonical, and then the dangling symbolic links it leaves in place
// (a link whose target does not exist yet) followed too: writing through one
// would create its target.
fs::path follow_links(fs::path p, std::error_code& ec) {
  for (int hops = 0; hops < 40; ++hops) {
    p = fs::weakly_canonical(p, ec);
    if (ec) return {};
    fs::path prefix, next;
    for (auto it = p.begin(); it != p.end() && next.empty(); ++it) {
      prefix /= *it;
      std::error_code missing;
      const fs::file_status st = fs::symlink_status(prefix, missing);
      if (!fs::exists(st)) return p;  // nothing exists below a missing element
      if (!fs::is_symlink(st)) continue;
      const fs::path target = fs::read_symlink(prefix, ec);
      if (ec) return {};
      next = target.is_absolute() ? target : prefix.parent_path() / target;
      for (auto rest = std::next(it); rest != p.end(); ++rest) next /= *rest;
    }
    if (next.empty()) return p;
    p = next;
  }
  ec = std::make_error_code(std::errc::too_many_symbolic_link_levels);
  return {};
}

}  // namespace

fs::path resolved_path(const fs::path& path, const FileLocation& where, const std::string& field) {
  std::error_code ec;
  fs::path p = fs::absolute(path.empty() ? fs::path(".") : path, ec);
  if (!ec) p = follow_links(p, ec);
  if (ec) throw InputError(where, field, "cannot resolve " + path.string() + ": " + ec.message());
  p = p.lexically_normal();
  if (!p.has_filename() && p != p.root_path()) p = p.parent_path();  // "dir/" -> "dir"
  return p;
}

bool lies_within(const fs::path& root, const fs::path& path) {
  const fs::path rel = path.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

fs::path contained_path(const fs::path& root, const fs::path& candidate, const FileLocation& where,
                        const std::string& field) {
  const fs::path r = resolved_path(root, where, field);
  const fs::path c = resolved_path(candidate, where, field);
  if (!lies_within(r, c))
    throw InputError(where, field,
                     candidate.string() + " resolves to " + c.string() + ", outside the results root " + r.string() +
                         ": outputs must stay within the results root (--results); `..` and symbolic links that "
                         "lead out of it are refused");
  return candidate;
}

namespace {

// The nearest ancestor of `p` (resolved) that exists; a folder is required there.
void require_folder_ancestor(const fs::path& p, const FileLocation& where, const std::string& field) {
  std::error_code ec;
  for (fs::path a = p.parent_path();; a = a.parent_path()) {
    if (fs::exists(a, ec)) {
      if (!fs::is_directory(a, ec)) throw InputError(where, field, a.string() + " is not a folder, so nothing can be written under it");
      return;
    }
    if (a == a.parent_path()) return;
  }
}

// Wherever an output file goes, its name can only be a file's ("dir/" and
// "dir/." are refused) and nothing but a regular file stands at it.
void require_file_name(const fs::path& candidate, const FileLocation& where, const std::string& field) {
  const fs::path name = candidate.filename();
  if (name.empty() || name == "." || name == "..")
    throw InputError(where, field, candidate.string() + " names a folder; give a file name");
}

void require_no_folder_at(const fs::path& resolved, const FileLocation& where, const std::string& field) {
  std::error_code ec;
  if (fs::exists(resolved, ec) && !fs::is_regular_file(resolved, ec))
    throw InputError(where, field, resolved.string() + (fs::is_directory(resolved, ec) ? " is a folder" : " is not a regular file") +
                                       "; give a file name");
}

}  // namespace

fs::path named_output_file_path(const fs::path& candidate, const FileLocation& where, const std::string& field) {
  require_file_name(candidate, where, field);
  require_no_folder_at(resolved_path(candidate, where, field), where, field);
  // The folder the file is written in (its temporary too), as named: a final
  // symbolic link is replaced by the rename, not written through.
  const fs::path folder = resolved_path(candidate.has_parent_path() ? candidate.parent_path() : fs::path("."), where, field);
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(where, field,
                     candidate.string() + ": the folder " + folder.string() +
                         (fs::exists(folder, ec) ? " is not a folder" : " does not exist") +
                         "; a file named on the command line goes into a folder that exists");
  return candidate;
}

void require_folder_path(const fs::path& folder, const FileLocation& where, const std::string& field) {
  const fs::path f = resolved_path(folder, where, field);
  std::error_code ec;
  if (fs::exists(f, ec)) {
    if (!fs::is_directory(f, ec)) throw InputError(where, field, f.string() + " is not a folder");
    return;
  }
  require_folder_ancestor(f, where, field);
}

fs::path spec_repository(const fs::path& spec_folder) {
  std::error_code ec;
  fs::path p = fs::absolute(spec_folder.empty() ? fs::path(".") : spec_folder, ec);
  if (!ec) p = fs::weakly_canonical(p, ec);
  if (ec) return {};
  p = p.lexically_normal();
  if (!p.has_filename() && p != p.root_path()) p = p.parent_path();
  for (;; p = p.parent_path()) {
    if (fs::exists(p / ".git", ec)) return p;
    if (p == p.parent_path()) return {};
  }
}

fs::path spec_input_path(const fs::path& spec_folder, const std::string& written, const FileLocation& where,
                         const std::string& field) {
  if (written.empty()) throw InputError(where, field, "must not be empty");
  const fs::path p(written);
  if (p.is_absolute()) return p;
  const fs::path joined = spec_folder / p;
  const fs::path repo = spec_repository(spec_folder);
  if (repo.empty()) return joined;
  const fs::path r = resolved_path(joined, where, field);
  if (!lies_within(repo, r))
    throw InputError(where, field,
                     "'" + written + "' resolves to " + r.string() + ", outside the spec's repository " + repo.string() +
                         ": a relative path in a spec must stay within the repository the spec is in (`..` and "
                         "symbolic links that lead out of it are refused; write an absolute path for a file elsewhere)");
  return joined;
}

void require_plain_name(const std::string& name, const FileLocation& where, const std::string& field,
                        const std::string& what) {
  const bool control =
      std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
  // A leading '-' reads as an option to every tool that is handed the folder;
  // a space at either end is invisible in a listing.
  const bool odd_start = !name.empty() && (name.front() == '-' || name.front() == ' ' || name.back() == ' ');
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos || control || odd_start)
    throw InputError(where, field,
                     (what.empty() ? "" : what + " ") + "'" + excerpt(name) +
                         "' names a folder and must be a plain name (not empty, no '/' or control character, not '.' "
                         "or '..', not starting with '-', no space at either end)");
  if (name.size() > kMaxNameBytes)
    throw InputError(where, field,
                     (what.empty() ? "" : what + " ") + "'" + name.substr(0, 16) + "...' names a folder and has " +
                         std::to_string(name.size()) + " characters; at most " + std::to_string(kMaxNameBytes) +
                         " are allowed");
}

bool has_extension(const fs::path& path, const std::string& lower_ext) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == lower_ext;
}

}  // namespace nefbm
