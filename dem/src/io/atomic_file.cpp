#include "dem/io/atomic_file.hpp"

#include "dem/io/errors.hpp"

#include <cerrno>
#include <cstring>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace dem::io {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

[[noreturn]] void fail(const fs::path& p, const std::string& what, int e) {
    throw IoError(p.string() + ": " + what + ": " + errno_text(e));
}

void make_parents(const fs::path& p) {
    const fs::path parent = p.parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) {
        throw IoError(p.string() + ": cannot create folder " + parent.string() +
                      ": " + ec.message());
    }
}

int open_for_write(const fs::path& tmp) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(tmp, "cannot create", errno);
    return fd;
}

// Returns 0 or the errno of the first failure; loops because write() may be
// partial and EINTR is not an error.
int write_all(int fd, const char* s, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, s, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            return errno;
        }
        s += w;
        n -= static_cast<std::size_t>(w);
    }
    return 0;
}

// Without this the rename itself may be lost on power failure even though
// the data was synced.
void fsync_parent(const fs::path& p) {
    fs::path parent = p.parent_path();
    if (parent.empty()) parent = ".";
    const int dfd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd < 0) return; // best effort: some file systems refuse this
    ::fsync(dfd);
    ::close(dfd);
}

// fsync + close + rename; on failure removes the temporary and throws.
void finish(int fd, const fs::path& tmp, const fs::path& target) {
    if (::fsync(fd) != 0) {
        const int e = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(target, "fsync failed", e);
    }
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        fail(target, "close failed", e);
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        fail(target, "cannot rename " + tmp.string() + " over it", e);
    }
    fsync_parent(target);
}

} // namespace

fs::path atomic_temp_path(const fs::path& p) {
    fs::path tmp = p;
    tmp += ".tmp." + std::to_string(static_cast<long long>(::getpid()));
    return tmp;
}

void write_file_atomic(const fs::path& p, std::string_view content) {
    make_parents(p);
    const fs::path tmp = atomic_temp_path(p);
    const int fd = open_for_write(tmp);
    if (const int e = write_all(fd, content.data(), content.size()); e != 0) {
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(p, "write failed", e);
    }
    finish(fd, tmp, p);
}

// A streambuf over a raw descriptor: std::filebuf hides its descriptor, and
// without one there is no fsync.
class AtomicOfstream::FdBuf : public std::streambuf {
public:
    explicit FdBuf(int fd) : fd_(fd), buf_(1 << 16) {
        setp(buf_.data(), buf_.data() + buf_.size());
    }
    ~FdBuf() override { close_fd(); }
    FdBuf(const FdBuf&) = delete;
    FdBuf& operator=(const FdBuf&) = delete;

    // Returns 0 or the errno of the first write failure seen so far.
    int drain() {
        if (err_ == 0) err_ = write_all(fd_, pbase(), static_cast<std::size_t>(pptr() - pbase()));
        setp(buf_.data(), buf_.data() + buf_.size());
        return err_;
    }
    int release() {
        const int fd = fd_;
        fd_ = -1;
        return fd;
    }
    void close_fd() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

protected:
    int_type overflow(int_type ch) override {
        if (drain() != 0) return traits_type::eof();
        if (!traits_type::eq_int_type(ch, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(ch);
            pbump(1);
        }
        return traits_type::not_eof(ch);
    }
    int sync() override { return drain() == 0 ? 0 : -1; }

private:
    int fd_;
    int err_ = 0;
    std::vector<char> buf_;
};

AtomicOfstream::AtomicOfstream(fs::path target)
    : std::ostream(nullptr), target_(std::move(target)), temp_(atomic_temp_path(target_)) {
    make_parents(target_);
    buf_ = std::make_unique<FdBuf>(open_for_write(temp_));
    rdbuf(buf_.get());
}

AtomicOfstream::~AtomicOfstream() {
    if (!committed_ && buf_) {
        buf_->close_fd();
        ::unlink(temp_.c_str());
    }
}

void AtomicOfstream::commit() {
    if (committed_) throw IoError(target_.string() + ": AtomicOfstream committed twice");
    if (!buf_) throw IoError(target_.string() + ": AtomicOfstream commit after a failed commit");
    const int e = buf_->drain();
    if (e != 0 || fail()) {
        rdbuf(nullptr);
        buf_.reset();
        ::unlink(temp_.c_str());
        setstate(std::ios::badbit);
        throw IoError(target_.string() + ": write failed" +
                      (e != 0 ? ": " + errno_text(e) : std::string()));
    }
    // finish() owns the descriptor and the temporary from here, also on failure.
    const int fd = buf_->release();
    finish(fd, temp_, target_);
    committed_ = true;
}

} // namespace dem::io
