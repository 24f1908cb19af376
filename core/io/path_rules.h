#pragma once
// Where paths from a user may lead (the "Paths" sections of jobs/README.md and
// configs/scenes/README.md). Every rule is checked on the path as the system
// resolves it (std::filesystem::weakly_canonical, `..` and symbolic links
// followed, a dangling one too), so neither can be used to get around it; a
// broken rule is an InputError naming the file, line, column and field given.
//
// - Outputs (run folders, the cache) stay within the results
//   root; a file the user names for render or tabulate --out goes where it is named.
// - A relative path in a spec (job spec or scene file) is resolved against the
//   spec's own folder and must stay within the spec's repository (the nearest
//   folder at or above the spec's that holds .git); an absolute path is taken
//   as written, and outside any repository there is no tree to stay in.
// - A name that becomes a folder (a run id, a scene's name) is a plain name.

#include <filesystem>
#include <string>

#include "util/error.h"

namespace nefbm {

// `path` as the system resolves it: absolute, `..` and symbolic links followed
// (also a dangling one, whose target a write would create), no trailing separator. An InputError at `where` for
// `field` when the system cannot (too long, a symbolic link loop, no permission).
std::filesystem::path resolved_path(const std::filesystem::path& path, const FileLocation& where,
                                    const std::string& field);

// Whether resolved `path` is `root` or lies under it (both resolved_path()s).
bool lies_within(const std::filesystem::path& root, const std::filesystem::path& path);

// An output path: `candidate` (relative ones to the working directory) must,
// resolved, lie within `root` resolved. Returns `candidate` as given; refused
// with an InputError at `where` for `field` naming both resolved paths.
std::filesystem::path contained_path(const std::filesystem::path& root, const std::filesystem::path& candidate,
                                     const FileLocation& where, const std::string& field);

// A file the user names on the command line (render or tabulate --out): the
// user's own choice, so not confined to the results root, but only a file:
// refused when the path can only name a folder (a trailing '/', '.' or
// '..'), when something other than a regular file stands there, and when its
// folder does not exist, which is never created. Returns `candidate` as given.
std::filesystem::path named_output_file_path(const std::filesystem::path& candidate, const FileLocation& where,
                                             const std::string& field);

// A folder outputs go under (the results root): refused when something other
// than a folder stands at it or at its nearest existing ancestor.
void require_folder_path(const std::filesystem::path& folder, const FileLocation& where, const std::string& field);

// The repository a spec in `spec_folder` belongs to: the nearest folder at or
// above it (resolved) holding a .git entry; empty when there is none.
std::filesystem::path spec_repository(const std::filesystem::path& spec_folder);

// A path `written` in a spec whose folder is `spec_folder`: absolute as
// written, relative against the folder (lexically: "folder/written", which is
// what is returned), and then, if relative and the spec is in a repository,
// refused unless it resolves within that repository. Empty is refused.
std::filesystem::path spec_input_path(const std::filesystem::path& spec_folder, const std::string& written,
                                      const FileLocation& where, const std::string& field);

// The longest name that becomes one folder (a job, run, scene or catalog id),
// in bytes: a scene-material folder joins two, and a file system takes 255 a
// path component.
inline constexpr size_t kMaxNameBytes = 64;

// A name that becomes one folder: not empty, no '/' or control character,
// not "." or "..", not starting with '-', no space at either end, at most
// kMaxNameBytes long. `what`
// says where the name comes from when it is not the field's value itself.
void require_plain_name(const std::string& name, const FileLocation& where, const std::string& field,
                        const std::string& what = "");

// Whether `path`'s extension is `lower_ext` (".exr") in any case: x.EXR is an
// EXR file as x.exr is.
bool has_extension(const std::filesystem::path& path, const std::string& lower_ext);

}  // namespace nefbm
