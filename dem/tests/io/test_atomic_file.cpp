#include "dem/io/atomic_file.hpp"
#include "dem/io/errors.hpp"

#include "io_test_util.hpp"

#include <catch2/catch.hpp>

using namespace dem::io;
using dem::io::test::entries_in;
using dem::io::test::slurp;
using dem::io::test::spit;
using dem::io::test::TempDir;

TEST_CASE("write_file_atomic creates parents and replaces content", "[io]") {
    TempDir dir("atomic");
    const auto p = dir / "a/b/c.txt";
    write_file_atomic(p, "first");
    CHECK(slurp(p) == "first");
    write_file_atomic(p, std::string("second\0binary", 13));
    CHECK(slurp(p) == std::string("second\0binary", 13));
    // The temporary is gone: only the target is left in its folder.
    CHECK(entries_in(p.parent_path()) == 1);
    CHECK(atomic_temp_path(p).string() == p.string() + ".tmp." + std::to_string(::getpid()));
}

TEST_CASE("write_file_atomic reports the file on failure", "[io]") {
    TempDir dir("atomic");
    spit(dir / "plain", "x");
    // A regular file where a folder is needed.
    const auto bad = dir / "plain/sub/out.txt";
    try {
        write_file_atomic(bad, "data");
        FAIL("expected IoError");
    } catch (const IoError& e) {
        CHECK_THAT(e.what(), Catch::Contains(bad.string()));
    }
}

TEST_CASE("AtomicOfstream publishes only on commit", "[io]") {
    TempDir dir("atomic");
    const auto p = dir / "out.txt";
    spit(p, "old");
    {
        AtomicOfstream out(p);
        out << "new " << 42;
        CHECK(std::filesystem::exists(out.temp_path()));
        CHECK(slurp(p) == "old"); // readers still see the old file
        out.commit();
        CHECK(out.committed());
        CHECK_THROWS_AS(out.commit(), IoError);
    }
    CHECK(slurp(p) == "new 42");
    CHECK(entries_in(dir.path()) == 1);
}

TEST_CASE("AtomicOfstream without commit leaves the target and no temporary", "[io]") {
    TempDir dir("atomic");
    const auto p = dir / "out.txt";
    spit(p, "old");
    std::filesystem::path tmp;
    {
        AtomicOfstream out(p);
        tmp = out.temp_path();
        // More than the internal buffer, so data really reached the temporary.
        out << std::string(200000, 'x');
        out.flush();
        CHECK(std::filesystem::file_size(tmp) == 200000);
    }
    CHECK_FALSE(std::filesystem::exists(tmp));
    CHECK(slurp(p) == "old");
    CHECK(entries_in(dir.path()) == 1);
}

TEST_CASE("AtomicOfstream writes large content intact", "[io]") {
    TempDir dir("atomic");
    const auto p = dir / "sub/big.bin";
    std::string expected;
    {
        AtomicOfstream out(p);
        for (int i = 0; i < 100000; ++i) {
            const std::string line = std::to_string(i) + '\n';
            out << line;
            expected += line;
        }
        out.commit();
    }
    CHECK(slurp(p) == expected);
}
