// Check suite of the write rule (sil/base/safe_write.hpp) and of SHA-256 (sil/base/sha256.hpp):
// outputs made by temporary + rename, never through a link, never over an input; refusals write
// nothing; the digests of FIPS 180-2's example messages.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sil/base/safe_write.hpp"
#include "sil/base/sha256.hpp"
#include "sil/base/text.hpp"
#include "tmp_dir.hpp"

#include <check.h>

namespace fs = std::filesystem;

namespace {

using sil_test::TmpDir;

std::string slurp(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

void put(const std::string& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

int temporaries(const std::string& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        n += e.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
    return n;
}

// The message of an OutputRefused thrown by f, or "" when none is thrown.
template <typename F> std::string refused(F f) {
    try {
        f();
    } catch (const sil::OutputRefused& e) {
        return e.what();
    }
    return "";
}

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// ck_assert_str_eq on a temporary std::string reads freed memory: compare the strings themselves.
void same(const std::string& got, const std::string& want) {
    ck_assert_msg(got == want, "got '%s', want '%s'", got.c_str(), want.c_str());
}

}  // namespace

START_TEST(test_writes_and_replaces_by_rename) {
    TmpDir t;
    const std::string p = t.sub("a.txt");
    sil::write_file_atomically(p, "one\n");
    same(slurp(p), "one\n");
    struct stat before {};
    ck_assert_int_eq(::stat(p.c_str(), &before), 0);
    sil::write_file_atomically(p, "two\n");
    struct stat after {};
    ck_assert_int_eq(::stat(p.c_str(), &after), 0);
    same(slurp(p), "two\n");
    ck_assert(before.st_ino != after.st_ino);  // a new file renamed over the old one, not rewritten in place
    ck_assert_int_eq(temporaries(t.path), 0);
    // replace = false: an existing file is refused, left as it is
    ck_assert(has(refused([&] { sil::write_file_atomically(p, "three\n", {}, false); }), "exists; not replaced"));
    same(slurp(p), "two\n");
}
END_TEST

START_TEST(test_link_at_the_output_refused) {
    TmpDir t;
    put(t.sub("results.lcmlog"), "precious");
    fs::create_directory(t.sub("out"));
    fs::create_symlink("../results.lcmlog", t.sub("out/x.lcmlog"));
    const std::string m = refused([&] { sil::write_file_atomically(t.sub("out/x.lcmlog"), "log"); });
    ck_assert_msg(has(m, "out/x.lcmlog: a symbolic link to '../results.lcmlog'"), "%s", m.c_str());
    same(slurp(t.sub("results.lcmlog")), "precious");
    ck_assert(fs::is_symlink(t.sub("out/x.lcmlog")));
    ck_assert_int_eq(temporaries(t.sub("out")), 0);
    // a dangling link: its target is not created
    fs::create_symlink(t.sub("nowhere"), t.sub("out/y"));
    ck_assert(has(refused([&] { sil::write_file_atomically(t.sub("out/y"), "x"); }), "symbolic link"));
    ck_assert(!fs::exists(t.sub("nowhere")));
}
END_TEST

START_TEST(test_input_at_the_output_refused) {
    TmpDir t;
    const std::string in = t.sub("fw.elf");
    put(in, "firmware");
    ck_assert(has(refused([&] { sil::write_file_atomically(in, "log", {in}); }), "is one of this program's inputs"));
    ::link(in.c_str(), t.sub("hard.lcmlog").c_str());  // a hard link of the input is the input
    ck_assert(has(refused([&] { sil::write_file_atomically(t.sub("hard.lcmlog"), "log", {in}); }), "inputs"));
    fs::create_symlink(in, t.sub("named.elf"));  // an input named through a link resolves to the output
    ck_assert(has(refused([&] { sil::write_file_atomically(in, "log", {t.sub("named.elf")}); }), "inputs"));
    same(slurp(in), "firmware");
    sil::write_file_atomically(t.sub("other"), "ok", {in, t.sub("missing")});  // missing inputs: ignored
    same(slurp(t.sub("other")), "ok");
}
END_TEST

START_TEST(test_directory_rules) {
    TmpDir t;
    fs::create_directory(t.sub("real"));
    fs::create_symlink(t.sub("real"), t.sub("link"));
    ck_assert(has(refused([&] { sil::OutputDir d(t.sub("link")); }), "link: a symbolic link; an output directory"));
    ck_assert(has(refused([&] { sil::write_file_atomically(t.sub("link/a"), "x"); }), "symbolic link"));
    ck_assert(fs::is_empty(t.sub("real")));
    put(t.sub("file"), "f");
    ck_assert(has(refused([&] { sil::OutputDir d(t.sub("file")); }), "exists and is not a directory"));
    ck_assert(has(refused([&] { sil::OutputDir d(t.sub("absent"), {}, false); }), "no such directory"));
    fs::create_directory(t.sub("d.txt"));
    ck_assert(has(refused([&] { sil::write_file_atomically(t.sub("d.txt"), "x"); }), "not a regular file"));
    // OutputDir makes missing directories, parents included; OutputFile makes none
    ck_assert(has(refused([&] { sil::write_file_atomically(t.sub("new/deeper/a.txt"), "a"); }), "no such directory"));
    ck_assert(!fs::exists(t.sub("new")));
    sil::OutputDir(t.sub("new/deeper")).write_file("a.txt", "a");
    same(slurp(t.sub("new/deeper/a.txt")), "a");
    // check_output_path: the same checks before anything is written
    ck_assert(has(refused([&] { sil::check_output_path(t.sub("none/x")); }), "no such directory"));
    ck_assert(has(refused([&] { sil::check_output_path(t.sub("link/x")); }), "symbolic link"));
    sil::check_output_path(t.sub("new/deeper/a.txt"));  // a regular file: may be replaced
    // the directory opened is the one written in, whatever happens at its path meanwhile
    fs::create_directory(t.sub("victim"));
    {
        sil::OutputDir d(t.sub("out"));
        fs::rename(t.sub("out"), t.sub("moved"));
        fs::create_symlink(t.sub("victim"), t.sub("out"));
        d.write_file("a.txt", "a");
    }
    same(slurp(t.sub("moved/a.txt")), "a");
    ck_assert(fs::is_empty(t.sub("victim")));
}
END_TEST

START_TEST(test_output_file_commit_and_abandon) {
    TmpDir t;
    const std::string p = t.sub("log");
    put(p, "old");
    {
        sil::OutputFile f(p);
        f.write("half");
    }  // not committed: the temporary goes, the old file stays
    same(slurp(p), "old");
    ck_assert_int_eq(temporaries(t.path), 0);
    {  // a link planted while the temporary is written is refused at commit()
        sil::OutputFile f(t.sub("late"));
        f.write("x");
        put(t.sub("target"), "keep");
        fs::create_symlink(t.sub("target"), t.sub("late"));
        ck_assert(has(refused([&] { f.commit(); }), "symbolic link"));
    }
    same(slurp(t.sub("target")), "keep");
    ck_assert_int_eq(temporaries(t.path), 0);
    {  // released descriptor: the caller writes and closes it
        sil::OutputFile f(p);
        const int fd = f.release_fd();
        ck_assert_int_eq(::write(fd, "new", 3), 3);
        ::close(fd);
        f.commit();
    }
    same(slurp(p), "new");
}
END_TEST

START_TEST(test_messages_quote_and_cap) {
    same(sil::quoted_for_message("a\x1b[2J\xff", 100), "a\\x1b[2J\\xff");
    same(sil::quoted_for_message(std::string(100000, 'x'), 4), "xxxx... (100000 bytes)");
}
END_TEST

START_TEST(test_sha256_fips_examples) {
    // FIPS 180-2, Appendix B: "abc", the 448-bit message, one million 'a'; and the empty message
    const std::string abc = "abc";
    same(sil::sha256_hex(abc.data(), abc.size()), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const std::string two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    same(sil::sha256_hex(two.data(), two.size()), "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    const std::string million(1000000, 'a');
    same(sil::sha256_hex(million.data(), million.size()),
         "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    same(sil::sha256_hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    // lengths around the padding boundary (55, 56, 64 bytes), against Python's hashlib:
    // hashlib.sha256(b"a" * n).hexdigest()
    const std::string a55(55, 'a'), a56(56, 'a'), a64(64, 'a');
    same(sil::sha256_hex(a55.data(), 55), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
    same(sil::sha256_hex(a56.data(), 56), "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
    same(sil::sha256_hex(a64.data(), 64), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
    TmpDir t;
    put(t.sub("f"), "abc");
    same(sil::sha256_file_hex(t.sub("f")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
END_TEST

int main() {
    Suite* s = suite_create("safe_write");
    const struct {
        const char* name;
        const TTest* test;
    } cases[] = {
        {"writes_and_replaces_by_rename", test_writes_and_replaces_by_rename},
        {"link_at_the_output_refused", test_link_at_the_output_refused},
        {"input_at_the_output_refused", test_input_at_the_output_refused},
        {"directory_rules", test_directory_rules},
        {"output_file_commit_and_abandon", test_output_file_commit_and_abandon},
        {"messages_quote_and_cap", test_messages_quote_and_cap},
        {"sha256_fips_examples", test_sha256_fips_examples},
    };
    for (const auto& c : cases) {
        TCase* tc = tcase_create(c.name);
        tcase_add_test(tc, c.test);
        suite_add_tcase(s, tc);
    }
    SRunner* sr = srunner_create(s);
    srunner_run_all(sr, CK_NORMAL);
    const int failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
