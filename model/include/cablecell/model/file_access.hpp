// SPDX-License-Identifier: GPL-3.0-or-later
// Reading input files and replacing output files without losing anything: inputs are read only
// when they are regular files of bounded size (never a FIFO that blocks or a device that never
// ends), and a writer replaces only a regular file the user may write, or a folder that holds
// nothing but what the same writer put there. docs/errors.md lists every refusal.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cablecell::model {

// The largest files read whole. A cell file is text of a few kB; a mesh of 5 million triangles
// is 250 MB as binary STL.
inline constexpr std::uintmax_t kMaxCellFileBytes = std::uintmax_t{16} << 20;
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{256} << 20;

// Reads `file` whole into `bytes` if it is a regular file (or a link to one) of at most
// `max_bytes`. A FIFO, device, socket or directory is refused without blocking; `error` (when
// not null) then says why, without the path ("it is a FIFO, not a regular file").
bool read_regular_file(const std::filesystem::path& file, std::uintmax_t max_bytes, std::string& bytes,
                       std::string* error = nullptr);

// The file that writing `file` would replace: `file` itself, or the regular file a symbolic link
// points to (writers write through links to regular files, so the link is kept). Refused, with
// the reason in `error`: a directory, FIFO, device or socket; a link that points nowhere; a file
// whose permission bits forbid writing it (as an editor would, even for root); a folder that does
// not exist or whose permission bits forbid creating a file in it.
std::optional<std::filesystem::path> replaceable_file(const std::filesystem::path& file,
                                                      std::string* error = nullptr);

// Atomic: writes a temporary file beside the target, flushes, then renames over it, keeping the
// old file's permission bits. On failure the old file is intact and `error` says why.
bool write_file_atomically(const std::filesystem::path& file, std::string_view contents,
                           std::string* error = nullptr);

// A writer of a whole folder (a controller package, a report): the names it writes and the file
// whose JSON "format" member marks a folder it wrote.
struct OutputFolderKind {
  std::string what;                // "controller package", for messages
  std::vector<std::string> names;  // every file name the writer may put in the folder
  std::string marker;              // one of `names`: a JSON object with "format": `format`
  std::string format;
};

// The folder that writing `folder` would replace: `folder` itself, or the folder a symbolic link
// points to. It may be missing (its parent must exist), empty, or a folder that this kind of
// writer wrote: the marker file is there with the right format, and every entry is a regular file
// the writer put there (listed in the folder's hidden `.cablecell-files`; in a folder without that
// list, named in `kind.names`). Anything else in it, a read-only folder, a file or a special file at that
// path, or a link that points nowhere is refused with the reason in `error`, naming the first entry
// the writer did not write.
std::optional<std::filesystem::path> replaceable_folder(const std::filesystem::path& folder,
                                                        const OutputFolderKind& kind,
                                                        std::string* error = nullptr);

// Writes `files` (name, contents) into a new folder beside the target and moves it into place in
// one step (renameat2 RENAME_EXCHANGE; where the file system lacks it, the old folder is set aside
// first, so a crash leaves the old folder or the new one, never a mix). The old folder's files are
// then removed one by one by name, so a file that appeared in it meanwhile is never deleted (the
// old folder then stays under its hidden name). Checks replaceable_folder() first. Every name in
// `files` must be in `kind.names`.
bool write_folder_atomically(const std::filesystem::path& folder,
                             const std::vector<std::pair<std::string, std::string>>& files,
                             const OutputFolderKind& kind, std::string* error = nullptr);

}  // namespace cablecell::model
