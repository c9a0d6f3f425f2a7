#include "muscle_emg/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <cerrno>
#include <climits>
#include <cstring>
#include <ctime>
#include <filesystem>

namespace muscle_emg {

namespace {

#ifdef F_OFD_SETLK
constexpr int set_lock = F_OFD_SETLK;  // per open file: a second open in this process cannot drop it
#else
constexpr int set_lock = F_SETLK;
#endif

// The folders of `directory` that do not exist yet, outermost first.
std::vector<std::string> missing_folders(const std::filesystem::path& directory) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (std::filesystem::path p = directory; !p.empty() && !std::filesystem::exists(p, ec);
       p = p.parent_path()) {
    missing.insert(missing.begin(), p.string());
    if (p == p.parent_path()) break;
  }
  return missing;
}

std::string holder_line(const std::string& holder) {
  std::string host(HOST_NAME_MAX + 1, '\0');
  if (gethostname(host.data(), host.size() - 1) != 0) host = "?";
  host.resize(std::strlen(host.c_str()));
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return fmt::format("pid {} on host {}, started {}: {}\n", getpid(), host, when, holder);
}

// What the lock file says about its holder (its first line), or a placeholder while it is empty.
std::string read_holder(int fd) {
  std::string text(4096, '\0');
  const ssize_t n = pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  text = text.substr(0, text.find('\n'));
  return text.empty() ? std::string("a run starting up, its details not yet written") : text;
}

struct Outcome {
  int fd = -1;
  std::string what, expected;  // a refusal, else empty
};

// Rank 0: creates the folders and takes the lock. A lock file that was removed or replaced
// between its open and the lock (its holder ending) is opened again.
Outcome take(const std::string& directory, const std::string& path, const std::string& holder,
             std::vector<std::string>& created) {
  namespace fs = std::filesystem;
  Outcome o;
  std::error_code ec;
  created = missing_folders(directory);
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory)) {
    created.clear();  // nothing of ours to remove
    o.what = "cannot create the directory (" + (ec ? ec.message() : std::string("not a directory")) + ")";
    o.expected = "a directory this user may create, or an existing writable one";
    return o;
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      o.what = fmt::format("cannot write into it ({}: {})", OutputLock::file_name, std::strerror(errno));
      o.expected = "a directory this user may write into";
      return o;
    }
    struct flock lock {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    if (fcntl(fd, set_lock, &lock) != 0) {
      const int error = errno;
      if (error == EAGAIN || error == EACCES) {
        o.what = "another run is writing there (" + read_holder(fd) + ")";
        o.expected =
            "a directory no running muscle-emg writes into: another --output, or wait until that run "
            "has ended";
      } else {
        o.what = fmt::format("cannot lock {} there ({})", OutputLock::file_name, std::strerror(error));
        o.expected = "a directory on a file system with POSIX locks";
      }
      ::close(fd);
      return o;
    }
    struct stat opened {
    }, named{};
    if (fstat(fd, &opened) != 0 || stat(path.c_str(), &named) != 0 || opened.st_ino != named.st_ino ||
        opened.st_dev != named.st_dev) {
      ::close(fd);  // its holder removed it as we opened it: take the new one
      continue;
    }
    const std::string line = holder_line(holder);
    if (ftruncate(fd, 0) != 0 ||
        pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
      o.what = fmt::format("cannot write into it ({}: {})", OutputLock::file_name, std::strerror(errno));
      o.expected = "a directory with room for a small file";
      ::unlink(path.c_str());
      ::close(fd);
      return o;
    }
    o.fd = fd;
    return o;
  }
  o.what = "its lock file keeps changing under us";
  o.expected = "one run at a time in a directory";
  return o;
}

void send(std::string& text, MPI_Comm comm) {
  unsigned long size = text.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, 0, comm);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, comm);
}

}  // namespace

std::unique_ptr<OutputLock> OutputLock::acquire(const std::string& directory, const std::string& holder,
                                                MPI_Comm comm, const Refuse& refuse) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::unique_ptr<OutputLock> lock(new OutputLock());
  lock->path_ = (std::filesystem::path(directory) / file_name).string();
  Outcome o;
  if (rank == 0) {
    o = take(directory, lock->path_, holder, lock->created_);
    lock->fd_ = o.fd;
  }
  send(o.what, comm);
  send(o.expected, comm);
  if (!o.what.empty()) {
    if (rank == 0) {  // nothing of ours stays behind
      for (auto f = lock->created_.rbegin(); f != lock->created_.rend(); ++f) ::rmdir(f->c_str());
      lock->created_.clear();
    }
    refuse(o.what, o.expected);
  }
  return lock;
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // still locked: a run that opened it meanwhile sees it gone and retries
  ::close(fd_);
  for (auto f = created_.rbegin(); f != created_.rend(); ++f) ::rmdir(f->c_str());  // only if empty
}

}  // namespace muscle_emg
