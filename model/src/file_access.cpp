// SPDX-License-Identifier: GPL-3.0-or-later
#include "cablecell/model/file_access.hpp"
#include "cablecell/model/json_document.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cablecell::model {
namespace {

namespace fs = std::filesystem;

bool fail(std::string* error, const std::string& why) {
  if (error != nullptr) *error = why;
  return false;
}

std::string in_quotes(const fs::path& p) { return "'" + p.string() + "'"; }

std::string mode_text(mode_t mode) {
  std::array<char, 8> text{};
  std::snprintf(text.data(), text.size(), "%04o", static_cast<unsigned>(mode & 07777));
  return text.data();
}

const char* type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

bool in_group(gid_t gid) {
  if (gid == ::getegid()) return true;
  std::array<gid_t, 256> groups{};
  const int n = ::getgroups(static_cast<int>(groups.size()), groups.data());
  return n > 0 && std::find(groups.begin(), groups.begin() + n, gid) != groups.begin() + n;
}

// The permission bits for this process's class (owner, group, others), as an editor reads them:
// root would be let through by the kernel, but a file or folder marked read-only stays so.
bool bits_allow(const struct stat& st, bool need_search) {
  mode_t write_bit = S_IWOTH;
  mode_t search_bit = S_IXOTH;
  if (st.st_uid == ::geteuid()) {
    write_bit = S_IWUSR;
    search_bit = S_IXUSR;
  } else if (in_group(st.st_gid)) {
    write_bit = S_IWGRP;
    search_bit = S_IXGRP;
  }
  return (st.st_mode & write_bit) != 0 && (!need_search || (st.st_mode & search_bit) != 0);
}

// Why bits_allow() said no, in an editor's words: "read-only" when nobody may write, else whose
// it is (a file of another user, writable by them only, is not read-only).
std::string not_writable(const struct stat& st, const char* what) {
  const std::string permissions = " (permissions " + mode_text(st.st_mode) + ")";
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
    return std::string(what) + " is read-only" + permissions;
  std::string owner = "user " + std::to_string(st.st_uid);
  if (const passwd* pw = ::getpwuid(st.st_uid); pw != nullptr && pw->pw_name != nullptr)
    owner = in_quotes(pw->pw_name);
  return std::string(what) + " is not writable by this user: it belongs to " + owner + permissions;
}

fs::path folder_of(const fs::path& p) { return p.has_parent_path() ? p.parent_path() : fs::path("."); }

// A folder in which a file may be created or renamed.
bool writable_folder(const fs::path& folder, const std::string& context, std::string* error) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOENT)
      return fail(error, context + ": the folder " + in_quotes(folder) + " does not exist");
    return fail(error,
                context + ": cannot use the folder " + in_quotes(folder) + ": " + std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode)) return fail(error, context + ": " + in_quotes(folder) + " is not a folder");
  if (!bits_allow(st, true))
    return fail(error, context + ": " + not_writable(st, ("the folder " + in_quotes(folder)).c_str()));
  return true;
}

// Where a symbolic link ends; nullopt with the reason when it points nowhere.
std::optional<fs::path> link_target(const fs::path& link, const std::string& context, std::string* error) {
  struct stat st {};
  if (::stat(link.c_str(), &st) != 0) {
    const int saved = errno;
    std::error_code ec;
    const fs::path to = fs::read_symlink(link, ec);
    const std::string why = saved == ENOENT  ? std::string("does not exist")
                            : saved == ELOOP ? std::string("leads into a loop of symbolic links")
                                             : std::string("cannot be reached: ") + std::strerror(saved);
    fail(error, context + ": it is a symbolic link to " + in_quotes(to) + ", which " + why);
    return std::nullopt;
  }
  std::error_code ec;
  fs::path target = fs::canonical(link, ec);
  if (ec) {
    fail(error, context + ": cannot resolve the symbolic link: " + ec.message());
    return std::nullopt;
  }
  return target;
}

// What a writer of `path` would replace: the path itself, or where a symbolic link to an existing
// file or folder ends; `status` is lstat() of that, when it exists.
struct OutputTarget {
  fs::path path;
  bool exists = false;
  struct stat status {};
};

std::optional<OutputTarget> output_target(const fs::path& path, const std::string& context,
                                          std::string* error) {
  OutputTarget t{path};
  t.exists = ::lstat(path.c_str(), &t.status) == 0;
  if (!t.exists && errno != ENOENT) {
    fail(error, context + ": " + std::strerror(errno));
    return std::nullopt;
  }
  if (t.exists && S_ISLNK(t.status.st_mode)) {
    auto resolved = link_target(path, context, error);
    if (!resolved) return std::nullopt;
    t.path = std::move(*resolved);
    t.exists = ::lstat(t.path.c_str(), &t.status) == 0;
  }
  return t;
}

bool sync_directory(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

bool has_marker(const fs::path& folder, const OutputFolderKind& kind) {
  std::string text;
  if (!read_regular_file(folder / kind.marker, kMaxCellFileBytes, text)) return false;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("format") && j["format"].is_string() &&
         j["format"].get<std::string>() == kind.format;
}

// The list of the files a writer put in a folder, kept in the folder: a file of the kind's
// names that a user added later (trajectory.yaml in a package exported without ROS 2) is then
// not taken for the writer's. Folders written without it are judged by the names alone.
constexpr const char* kWrittenFiles = ".cablecell-files";
constexpr const char* kWrittenFilesFormat = "cablecell-files";

std::string written_files_text(const std::vector<std::pair<std::string, std::string>>& files) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto& file : files) names.push_back(file.first);
  return json_document_text({{"format", kWrittenFilesFormat}, {"version", 1}, {"files", names}}, -1) + "\n";
}

// The names the folder's list holds (only names of `kind`), or nullopt without a readable list.
std::optional<std::vector<std::string>> written_files(const fs::path& folder, const OutputFolderKind& kind) {
  std::string text;
  if (!read_regular_file(folder / kWrittenFiles, kMaxCellFileBytes, text)) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("format", "") != kWrittenFilesFormat || !j.contains("files") ||
      !j["files"].is_array())
    return std::nullopt;
  std::vector<std::string> names;
  for (const auto& name : j["files"]) {
    if (name.is_string() &&
        std::find(kind.names.begin(), kind.names.end(), name.get<std::string>()) != kind.names.end())
      names.push_back(name.get<std::string>());
  }
  return names;
}

// Removes the files a writer of `kind` put in a folder, then the folder; anything else stays.
void remove_written_folder(const fs::path& folder, const OutputFolderKind& kind) {
  const auto listed = written_files(folder, kind);
  for (const auto& name : listed ? *listed : kind.names) ::unlink((folder / name).c_str());
  ::unlink((folder / kWrittenFiles).c_str());
  ::rmdir(folder.c_str());
}

}  // namespace

bool read_regular_file(const fs::path& file, std::uintmax_t max_bytes, std::string& bytes,
                       std::string* error) {
  // stat() before open(): opening a device or a FIFO can block or act on the device.
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return fail(error, std::string(std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    return fail(error, std::string("it is ") + type_name(st.st_mode) + ", not a regular file");
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return fail(error, std::string(std::strerror(errno)));
  // The path may have been swapped between stat() and open().
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail(error, "it is not a regular file");
  }
  const auto too_large = [&] {
    return fail(error, "it is larger than " + std::to_string(max_bytes >> 20) +
                           " MiB, the most Cablecell reads (docs/errors.md)");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    ::close(fd);
    return too_large();
  }
  bytes.clear();
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  std::array<char, 1 << 16> chunk{};
  for (;;) {
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      return fail(error, std::string(std::strerror(saved)));
    }
    if (n == 0) break;
    // A file that grows while it is read is still bounded.
    if (bytes.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      return too_large();
    }
    bytes.append(chunk.data(), static_cast<std::size_t>(n));
  }
  ::close(fd);
  return true;
}

namespace {

// replaceable_file(), keeping what it read of the target for the writer.
std::optional<OutputTarget> checked_file(const fs::path& file, std::string* error) {
  if (file.empty()) {
    fail(error, "no file name given");
    return std::nullopt;
  }
  const std::string context = "cannot write " + in_quotes(file);
  auto resolved = output_target(file, context, error);
  if (!resolved) return std::nullopt;
  const auto& [target, exists, st] = *resolved;
  if (exists) {
    if (S_ISDIR(st.st_mode)) {
      fail(error, context + ": it is a directory");
      return std::nullopt;
    }
    if (!S_ISREG(st.st_mode)) {
      fail(error, context + ": it is " + type_name(st.st_mode) + ", not a regular file");
      return std::nullopt;
    }
    if (!bits_allow(st, false)) {
      fail(error, context + ": " + not_writable(st, "the file"));
      return std::nullopt;
    }
  }
  if (!writable_folder(folder_of(target), context, error)) return std::nullopt;
  return resolved;
}

}  // namespace

std::optional<fs::path> replaceable_file(const fs::path& file, std::string* error) {
  auto checked = checked_file(file, error);
  if (!checked) return std::nullopt;
  return std::move(checked->path);
}

bool write_file_atomically(const fs::path& requested, std::string_view contents, std::string* error) {
  const auto target = checked_file(requested, error);
  if (!target) return false;
  const fs::path& file = target->path;
  const fs::path folder = folder_of(file);
  // The temporary lives beside the target so that rename() stays within one file system.
  std::string temp = (folder / ("." + file.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0)
    return fail(error, "cannot write " + in_quotes(file) + ": cannot create a file in " + in_quotes(folder) +
                           ": " + std::strerror(errno));
  const auto abandon = [&](const std::string& why) {
    const int saved = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    return fail(error, "cannot write " + in_quotes(file) + ": " + why + ": " + std::strerror(saved));
  };
  // Keep the permissions of the file being replaced; a new file gets the usual 0666 & ~umask.
  mode_t mode = 0;
  if (target->exists) {
    mode = target->status.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  if (::fchmod(fd, mode) != 0) return abandon("cannot set permissions");
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return abandon("write failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) return abandon("fsync failed");
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    return fail(error, "cannot write " + in_quotes(file) + ": close failed: " + std::strerror(saved));
  }
  if (std::rename(temp.c_str(), file.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    return fail(error, "cannot replace " + in_quotes(file) + ": " + std::strerror(saved));
  }
  // Make the rename itself durable.
  sync_directory(folder);
  return true;
}

std::optional<fs::path> replaceable_folder(const fs::path& requested, const OutputFolderKind& kind,
                                           std::string* error) {
  if (requested.empty()) {
    fail(error, "no folder given");
    return std::nullopt;
  }
  // "pkg/" names the folder pkg.
  const fs::path named = requested.filename().empty() ? requested.parent_path() : requested;
  const std::string context = "cannot write the " + kind.what + " to " + in_quotes(named);
  auto resolved = output_target(named, context, error);
  if (!resolved) return std::nullopt;
  const auto& [target, exists, st] = *resolved;
  if (exists) {
    if (!S_ISDIR(st.st_mode)) {
      fail(error, context + ": it is " +
                      (S_ISREG(st.st_mode) ? std::string("a file") : std::string(type_name(st.st_mode))) +
                      ", not a folder");
      return std::nullopt;
    }
    if (!bits_allow(st, true)) {
      fail(error, context + ": " + not_writable(st, "the folder"));
      return std::nullopt;
    }
    std::error_code ec;
    fs::directory_iterator it(target, ec);
    if (ec) {
      fail(error, context + ": cannot list the folder: " + ec.message());
      return std::nullopt;
    }
    bool empty = true;
    const auto listed = written_files(target, kind);
    const std::vector<std::string>& written = listed ? *listed : kind.names;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      empty = false;
      const std::string name = it->path().filename().string();
      struct stat entry {};
      const bool ours =
          (name == kWrittenFiles || std::find(written.begin(), written.end(), name) != written.end()) &&
          ::lstat(it->path().c_str(), &entry) == 0 && S_ISREG(entry.st_mode);
      if (!ours) {
        fail(error, context + ": it holds " + in_quotes(name) + ", which is not part of a Cablecell " +
                        kind.what + "; only a new or empty folder, or one that holds a " + kind.what +
                        " and nothing else, is replaced");
        return std::nullopt;
      }
    }
    if (ec) {
      fail(error, context + ": cannot list the folder: " + ec.message());
      return std::nullopt;
    }
    if (!empty && !has_marker(target, kind)) {
      fail(error, context + ": it holds no " + kind.marker + " with \"format\": \"" + kind.format +
                      "\", so it is not a Cablecell " + kind.what + "; choose a new or empty folder");
      return std::nullopt;
    }
  }
  if (!writable_folder(folder_of(target), context, error)) return std::nullopt;
  return target;
}

bool write_folder_atomically(const fs::path& requested,
                             const std::vector<std::pair<std::string, std::string>>& files,
                             const OutputFolderKind& kind, std::string* error) {
  const auto target = replaceable_folder(requested, kind, error);
  if (!target) return false;
  const fs::path& directory = *target;
  const std::string context = "cannot write the " + kind.what + " to " + in_quotes(directory);
  for (const auto& [name, contents] : files) {
    if (std::find(kind.names.begin(), kind.names.end(), name) == kind.names.end())
      return fail(error, context + ": " + in_quotes(name) + " is not a file of a " + kind.what);
  }
  const fs::path parent = folder_of(directory);
  struct stat old {};
  const bool exists = ::stat(directory.c_str(), &old) == 0;

  std::string temp = (parent / ("." + directory.filename().string() + ".new-XXXXXX")).string();
  if (::mkdtemp(temp.data()) == nullptr)
    return fail(error,
                context + ": cannot create a folder in " + in_quotes(parent) + ": " + std::strerror(errno));
  const fs::path staging(temp);
  const auto abandon = [&](const std::string& why) {
    remove_written_folder(staging, kind);
    return fail(error, context + ": " + why);
  };
  for (const auto& [name, contents] : files) {
    std::string why;
    if (!write_file_atomically(staging / name, contents, &why)) return abandon(why);
  }
  if (std::string why; !write_file_atomically(staging / kWrittenFiles, written_files_text(files), &why))
    return abandon(why);
  // mkdtemp gives 0700: take the old folder's permissions, or the usual 0777 & ~umask.
  mode_t mode = 0;
  if (exists) {
    mode = old.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0777 & ~mask;
  }
  if (::chmod(staging.c_str(), mode) != 0)
    return abandon(std::string("cannot set the folder's permissions: ") + std::strerror(errno));
  if (!sync_directory(staging))
    return abandon(std::string("cannot flush the files: ") + std::strerror(errno));

  std::error_code ec;
  if (!exists || fs::is_empty(directory, ec)) {
    // rename() replaces a missing or empty folder in one step.
    if (::rename(staging.c_str(), directory.c_str()) != 0)
      return abandon(std::string("cannot move the new folder into place: ") + std::strerror(errno));
  } else if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, directory.c_str(), RENAME_EXCHANGE) == 0) {
    // The old folder now sits at the staging name.
    remove_written_folder(staging, kind);
  } else {
    // No exchange on this file system: set the old folder aside first; a crash between the two
    // renames leaves both folders, never neither.
    std::string aside = (parent / ("." + directory.filename().string() + ".previous-XXXXXX")).string();
    if (::mkdtemp(aside.data()) == nullptr || ::rmdir(aside.c_str()) != 0)
      return abandon(std::string("cannot set the previous folder aside: ") + std::strerror(errno));
    if (::rename(directory.c_str(), aside.c_str()) != 0)
      return abandon(std::string("cannot set the previous folder aside: ") + std::strerror(errno));
    if (::rename(staging.c_str(), directory.c_str()) != 0) {
      const int saved = errno;
      ::rename(aside.c_str(), directory.c_str());
      return abandon(std::string("cannot move the new folder into place: ") + std::strerror(saved));
    }
    remove_written_folder(aside, kind);
  }
  sync_directory(parent);
  return true;
}

}  // namespace cablecell::model
