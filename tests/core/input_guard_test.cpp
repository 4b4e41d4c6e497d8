// core's guards against hostile input: printable text, the JSON depth scan, signals while writing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/json_depth.h"
#include "core/text.h"

namespace fs = std::filesystem;
using namespace penumbra;

TEST(Printable, EscapesControlBytesAndInvalidUtf8) {
  EXPECT_EQ(printable("plain text"), "plain text");
  EXPECT_EQ(printable("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(printable("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printable(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(printable("del\x7f"), "del\\x7f");
  EXPECT_EQ(printable("bad\xff\xfe"), "bad\\xff\\xfe");
  EXPECT_EQ(printable("cut\xe2\x82"), "cut\\xe2\\x82");          // a truncated sequence
  EXPECT_EQ(printable("over\xc0\xaf"), "over\\xc0\\xaf");        // an overlong '/'
  EXPECT_EQ(printable("c1\xc2\x9b"), "c1\\xc2\\x9b");            // U+009B, a C1 control
  EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
}

TEST(XmlEscape, ReplacesTheFourSpecialCharacters) {
  EXPECT_EQ(xmlEscape(R"(a<b & "c">d)"), "a&lt;b &amp; &quot;c&quot;&gt;d");
  EXPECT_EQ(xmlEscape("plain text, 1.5 m"), "plain text, 1.5 m");
  EXPECT_EQ(xmlEscape(""), "");
}

TEST(Printable, CutsLongTextInTheMiddle) {
  std::string s = "head:" + std::string(10000, 'x') + ":tail";
  std::string p = printable(s, 100);
  EXPECT_LE(p.size(), 100u);
  EXPECT_EQ(p.rfind("head:", 0), 0u);
  EXPECT_EQ(p.substr(p.size() - 5), ":tail");
  EXPECT_NE(p.find("..."), std::string::npos);
  EXPECT_EQ(printable(std::string(100, 'y'), 100), std::string(100, 'y'));
  // The cut never splits a UTF-8 character.
  std::string euros;
  for (int i = 0; i < 1000; ++i) euros += "\xe2\x82\xac";
  std::string q = printable(euros, 101);
  EXPECT_EQ(printable(q, 100000), q);  // still valid UTF-8: nothing to escape
}

TEST(JsonDepth, CountsBracketsOutsideStrings) {
  EXPECT_EQ(jsonDepth("3").depth, 0);
  EXPECT_EQ(jsonDepth("{}").depth, 1);
  EXPECT_EQ(jsonDepth(R"({"a": [1, {"b": [[]]}]})").depth, 5);
  EXPECT_EQ(jsonDepth(R"({"a": "[[[[{{{{"})").depth, 1);
  EXPECT_EQ(jsonDepth(R"({"a\"[[[": "\\"})").depth, 1);
  EXPECT_EQ(jsonDepth(R"(["\"", [["\\\"[["]]])").depth, 3);
}

TEST(JsonDepth, RefusesPastTheLimitNamingWhere) {
  std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(checkJsonDepth("f.json", ok));
  std::string deep = "{\"a\":\n  " + std::string(30000, '[') + std::string(30000, ']') + "}";
  try {
    checkJsonDepth("f.json", deep);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: JSON nested deeper than 256 levels (line 2, column 258)");
  }
}

TEST(JsonDepth, RefusesANulByteNamingWhere) {
  try {
    checkJsonDepth("f.json", std::string("{\"a\": 1}\n\0{}", 12));
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: a NUL byte at line 2, column 1 (JSON text has none)");
  }
}

TEST(InputErrorText, ANulInTheMessageIsShownNotCutShort) {
  EXPECT_EQ(std::string(InputError(std::string("a\0b: no such file", 17)).what()), "a\\0b: no such file");
}

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("penumbra_guard_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

bool onlyFileIs(const fs::path& dir, const std::vector<std::string>& names) {
  std::vector<std::string> seen;
  for (const auto& e : fs::directory_iterator(dir)) seen.push_back(e.path().filename().string());
  std::sort(seen.begin(), seen.end());
  return seen == names;
}
}  // namespace

TEST(WriteAll, AFailingWriteLeavesNoTargetAndNoTemporary) {
  fs::path a = scratch("all_a.txt"), b = scratch("all_b.txt");
  fs::remove_all(a.parent_path());
  fs::create_directories(a.parent_path());
  std::ofstream(b) << "old";
  auto text = [](const char* s) { return [s](const std::string& tmp) { std::ofstream(tmp) << s; }; };
  EXPECT_THROW(writeAllAtomically({{a.string(), text("new a")},
                                   {b.string(), [](const std::string& tmp) {
                                      std::ofstream(tmp) << "half";
                                      throw InputError("disk full");
                                    }}}),
               InputError);
  EXPECT_TRUE(onlyFileIs(a.parent_path(), {"all_b.txt"}));
  std::ifstream in(b);
  std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(got, "old");
  writeAllAtomically({{a.string(), text("A")}, {b.string(), text("B")}});
  EXPECT_TRUE(onlyFileIs(a.parent_path(), {"all_a.txt", "all_b.txt"}));
  fs::remove_all(a.parent_path());
}

// The temporary is written completely, then the rename fails (the destination is an existing,
// non-empty folder: rename(2) will not put a file over a directory). The destination stays as
// it was, the temporary is removed, and the error names the destination. Checked for one file
// and for the second of a set, whose first file is renamed before the failure.
TEST(WriteAll, AFailingRenameLeavesTheDestinationAndNoTemporary) {
  const fs::path dir = scratch("x").parent_path();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path dest = dir / "out.txt";
  fs::create_directories(dest);
  std::ofstream(dest / "keep.txt") << "old";
  std::string tmp;
  bool written = false;
  try {
    writeAtomically(dest.string(), [&](const std::string& t) {
      tmp = t;
      std::ofstream(t) << "new";
      written = fs::file_size(t) == 3;  // the write itself succeeded
    });
    ADD_FAILURE() << "renaming over a folder did not fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dest.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(written) << "the failure came before the rename";
  EXPECT_EQ(fs::path(tmp).parent_path(), dir) << tmp;
  EXPECT_FALSE(fs::exists(tmp)) << tmp;
  EXPECT_TRUE(fs::is_directory(dest));
  EXPECT_TRUE(onlyFileIs(dest, {"keep.txt"}));
  EXPECT_TRUE(onlyFileIs(dir, {"out.txt"}));
  {
    std::ifstream in(dest / "keep.txt");
    std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(got, "old");
  }
  EXPECT_THROW(writeTextAtomically(dest.string(), "new"), InputError);
  EXPECT_TRUE(onlyFileIs(dir, {"out.txt"}));
  EXPECT_TRUE(onlyFileIs(dest, {"keep.txt"}));

  // In a set, the second file's rename fails: no temporary of either is left (whether a.txt,
  // renamed first, is in place is not what this checks).
  const fs::path a = dir / "a.txt";
  std::vector<std::string> tmps;
  auto text = [&](const char* s) {
    return [&tmps, s](const std::string& t) {
      tmps.push_back(t);
      std::ofstream(t) << s;
    };
  };
  EXPECT_THROW(writeAllAtomically({{a.string(), text("A")}, {dest.string(), text("new")}}), InputError);
  ASSERT_EQ(tmps.size(), 2u);
  for (const std::string& t : tmps) EXPECT_FALSE(fs::exists(t)) << t;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "a.txt" || n == "out.txt") << n << " left behind";
  }
  EXPECT_TRUE(onlyFileIs(dest, {"keep.txt"}));
  fs::remove_all(dir);
}

// A signal while a file is being written: the temporary is removed and the exit is 128 + signal.
TEST(WriteAll, ASignalDuringTheWriteRemovesTheTemporary) {
  fs::path dir = scratch("x").parent_path();
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& sc : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}, std::pair{SIGHUP, 129}}) {
    const int sig = sc.first, code = sc.second;
    pid_t pid = ::fork();
    if (pid == 0) {
      installInterruptHandlers();
      writeAtomically((dir / "image.exr").string(), [sig](const std::string& tmp) {
        std::ofstream(tmp) << "partial";
        ::raise(sig);
        ::_exit(0);  // not reached: the handler exits
      });
      ::_exit(1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), code);
    EXPECT_TRUE(onlyFileIs(dir, {}));
  }
  fs::remove_all(dir);
}

// Inside a CancellableScope the signal is only recorded, for the work to poll.
TEST(WriteAll, ACancellableScopeRecordsTheSignal) {
  pid_t pid = ::fork();
  if (pid == 0) {
    installInterruptHandlers();
    CancellableScope scope;
    ::raise(SIGTERM);
    ::_exit(interruptSignal() == SIGTERM && interruptExitCode() == 143 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// A second signal once the run has claimed its "interrupted" line (it is on its way out) neither
// exits before it nor prints a second line; before the claim it exits at once, printing the one.
TEST(WriteAll, ASecondSignalAfterTheReportIsClaimedPrintsNothingMore) {
  for (const bool claimFirst : {true, false}) {
    int err[2];
    ASSERT_EQ(::pipe(err), 0);
    pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(err[1], 2);
      installInterruptHandlers();
      CancellableScope scope;
      ::raise(SIGTERM);  // recorded: the work unwinds
      if (claimFirst) {
        const bool first = claimInterruptReport(), second = claimInterruptReport();
        if (!first || second) ::_exit(1);  // claimed once only
      }
      ::raise(SIGTERM);  // the impatient second one
      ::_exit(0);
    }
    ::close(err[1]);
    std::string text;
    char buf[256];
    for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) > 0;) text.append(buf, size_t(n));
    ::close(err[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    if (claimFirst) {
      EXPECT_EQ(WEXITSTATUS(status), 0) << "the second signal must wait for the claimed report";
      EXPECT_EQ(text, "");
    } else {
      EXPECT_EQ(WEXITSTATUS(status), 143);
      EXPECT_EQ(text, "penumbra: interrupted by SIGTERM\n");
    }
  }
}
