#include "springopt/output_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "springopt/types.hpp"

namespace springopt {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTag = ".springopt-incomplete.";

std::string host_name() {
  char h[256] = {0};
  if (::gethostname(h, sizeof h - 1) != 0 || !h[0]) return "host";
  std::string s(h);
  for (char& c : s)
    if (c == '/' || c == '.') c = '_';  // the host is one dot-free token of the name
  return s;
}

const std::string& host() {
  static const std::string h = host_name();
  return h;
}

std::string quoted(const std::string& what, const std::string& file) { return what + " \"" + file + "\""; }

// ---- the temporary being written, for the signal handler ----------------------------------
char g_tmp[4096];
volatile std::sig_atomic_t g_tmp_set = 0;

extern "C" void remove_temporary_and_reraise(int sig) {
  if (g_tmp_set) ::unlink(g_tmp);  // async-signal-safe
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;  // keep nohup's choice
      struct sigaction sa {};
      sa.sa_handler = remove_temporary_and_reraise;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  });
}

// Registers the temporary (the caller holds g_write_mutex).
void track(const fs::path& tmp) {
  const std::string s = tmp.string();
  g_tmp_set = 0;
  if (s.size() >= sizeof g_tmp) return;
  std::memcpy(g_tmp, s.c_str(), s.size() + 1);
  g_tmp_set = 1;
}
void untrack() { g_tmp_set = 0; }
std::mutex g_write_mutex;

fs::path folder_of(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// Opens `tmp` for writing (new file); returns the descriptor or -1 with errno set.
int create_new(const fs::path& tmp) { return ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); }

// Writes everything; returns 0 or the errno of the failure.
int write_all(int fd, std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(w);
  }
  return 0;
}

void check_target_name(const std::string& file, const std::string& what) {
  if (file.empty()) throw InputError(what + " \"\": empty file name (name the file to write)");
  const fs::path target(file);
  std::error_code ec;
  if (!target.has_filename() || fs::is_directory(target, ec))
    throw InputError(quoted(what, file) + ": is a folder; name a file to write (e.g. " +
                     (fs::path(file) / "results.json").string() + ")");
}

}  // namespace

fs::path temporary_for(const fs::path& target, bool folder) {
  const std::string suffix = std::string(kTag) + host() + "." + std::to_string(::getpid());
  if (folder) return fs::path(target.string() + suffix);
  return folder_of(target) / ("." + target.filename().string() + suffix);
}

int remove_stale_temporaries(const fs::path& target) {
  std::error_code ec;
  int removed = 0;
  const std::string mine = std::string(kTag) + host() + ".";
  for (fs::directory_iterator it(folder_of(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto at = name.rfind(mine);
    if (at == std::string::npos) continue;
    const std::string pid_text = name.substr(at + mine.size());
    if (pid_text.empty() || pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid == ::getpid()) continue;                     // our own, in use
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // the process is alive (or not ours to judge)
    std::error_code rm;
    if (fs::remove_all(it->path(), rm) > 0 && !rm) ++removed;
  }
  return removed;
}

// Removes the stale temporaries of `target` and proves that `folder` (where its temporary
// goes) can be written, by creating and removing one; else InputError "NAMED: cannot write
// in the folder FOLDER: REASON".
static void probe_folder(const fs::path& target, const fs::path& folder, const std::string& named) {
  remove_stale_temporaries(target);
  const fs::path probe = temporary_for(target);
  const int fd = create_new(probe);
  if (fd < 0) {
    const int err = errno;
    throw InputError(named + ": cannot write in the folder " + folder.string() + ": " + std::strerror(err));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_output_file(const std::string& file, const std::string& what) {
  check_target_name(file, what);
  const fs::path target(file);
  const fs::path dir = folder_of(target);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(quoted(what, file) + ": cannot create the folder " + dir.string() + ": " + ec.message());
  } else if (!fs::is_directory(dir, ec)) {
    throw InputError(quoted(what, file) + ": " + dir.string() + " is not a folder");
  }
  probe_folder(target, dir, quoted(what, file));
}

void check_output_folder(const std::string& dir_name, const std::string& what) {
  fs::path dir(dir_name);
  while (!dir.has_filename() && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();
  if (dir_name.empty() || dir.empty() || dir == dir.root_path() || dir.filename() == "." || dir.filename() == "..")
    throw InputError(quoted(what, dir_name) + ": must name a folder to create (not empty, . or .. or /)");
  const fs::path parent = folder_of(dir);
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw InputError(quoted(what, dir_name) + ": the parent folder " + parent.string() + " does not exist");
  probe_folder(dir, parent, quoted(what, dir_name));
}

void write_file_atomically(const std::string& file, const std::string& text) {
  write_file_atomically_streamed(file, [&](const TextSink& put) { put(text); });
}

void write_file_atomically_streamed(const std::string& file, const std::function<void(const TextSink&)>& produce) {
  check_target_name(file, "--out");
  const fs::path target(file);
  const fs::path dir = folder_of(target);
  std::error_code ec;
  fs::create_directories(dir, ec);
  remove_stale_temporaries(target);
  install_handlers();
  std::lock_guard<std::mutex> lock(g_write_mutex);
  const fs::path tmp = temporary_for(target);
  ::unlink(tmp.c_str());  // a leftover of this very pid (pid reuse)
  track(tmp);             // before the file exists: a signal from here on removes it
  const int fd = create_new(tmp);
  if (fd < 0) {
    const int err = errno;
    untrack();
    throw InputError(file + ": cannot write the output file in " + dir.string() + ": " + std::strerror(err));
  }
  int err = 0;
  // Pieces are gathered into blocks of kBlock bytes (fewer system calls); a piece at least
  // that large goes straight through.
  constexpr std::size_t kBlock = 1u << 18;
  std::string block;
  const auto flush = [&] {
    if (!err && !block.empty()) err = write_all(fd, block);
    block.clear();
  };
  try {
    produce([&](std::string_view piece) {
      if (err) return;
      if (block.size() + piece.size() > kBlock) flush();
      if (piece.size() >= kBlock) {
        err = write_all(fd, piece);
      } else {
        block.append(piece.data(), piece.size());
      }
    });
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    untrack();
    throw;
  }
  flush();
  if (!err && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (!err && ::rename(tmp.c_str(), target.c_str()) != 0) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    untrack();
    throw InputError(file + ": writing the output file failed: " + std::strerror(err) +
                     " (the previous file, if any, is unchanged)");
  }
  untrack();
}

}  // namespace springopt
