// A temporary directory for the SIL's Check suites: made under $TMPDIR (or /tmp) when the fixture
// is made, removed with everything in it when it goes. Shared by the sweep's suites
// (sweep_fixtures.hpp), the write rule's and the sweep rules' suites.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <check.h>  // last: its macros clash with some standard headers when included before them

namespace sil_test {

inline std::string make_tmpdir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/sil_test.XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    ck_assert_ptr_nonnull(mkdtemp(buf.data()));
    return std::string(buf.data());
}

struct TmpDir {
    std::string path = make_tmpdir();
    TmpDir() = default;
    TmpDir(const TmpDir&) = delete;
    TmpDir& operator=(const TmpDir&) = delete;
    ~TmpDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    std::string sub(const std::string& name) const { return (std::filesystem::path(path) / name).string(); }
};

}  // namespace sil_test
