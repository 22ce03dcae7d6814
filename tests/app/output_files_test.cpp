// Output files are written whole or not at all, announced, and listed (interface.md "Files").
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "exit_status.hpp"
#include "output/output_files.hpp"
#include "temp_dir.hpp"

namespace hexaglide::app {
namespace {

using testing::entries;
using testing::read_file;
using testing::TempDir;

TEST(OutputFiles, CommittedFileIsWholeAnnouncedAndListed) {
  TempDir dir;
  std::ostringstream announce;
  OutputDir out(dir / "new/sub", &announce);  // created on demand
  out.write_file("a.csv", "t,x\n0,1\n");
  const auto path = dir / "new/sub/a.csv";
  EXPECT_EQ(read_file(path), "t,x\n0,1\n");
  EXPECT_EQ(announce.str(), "Wrote " + path.string() + "\n");
  EXPECT_EQ(out.written(), (std::vector<std::string>{path.string()}));
  EXPECT_EQ(entries(dir / "new/sub"), 1);  // no temporary file left
}

TEST(OutputFiles, NothingIsLeftWhenTheWriterFailsHalfway) {
  TempDir dir;
  OutputDir out(dir.path(), nullptr);
  dir.write("a.csv", "old content");
  try {
    AtomicFile f = out.open("a.csv");
    BufferedWriter w(f, 16);
    for (int i = 0; i < 100; ++i) w.put("some line of text\n");
    throw std::runtime_error("the computation failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_file(dir / "a.csv"), "old content");  // the old file is untouched
  EXPECT_EQ(entries(dir.path()), 1);
  EXPECT_TRUE(out.written().empty());
}

TEST(OutputFiles, BufferedWriterKeepsFullPrecisionAcrossFlushes) {
  const double kAwkward = 1157.6460072134567 + 1e-13;
  TempDir dir;
  OutputDir out(dir.path(), nullptr);
  {
    AtomicFile f = out.open("n.csv");
    BufferedWriter w(f, 8);  // raised to the 64-byte minimum: many flushes below
    for (int i = 0; i < 50; ++i) {
      w.put(kAwkward * i);
      w.put(',');
      w.put(-i);
      w.put('\n');
    }
    w.flush();
    f.commit();
  }
  std::istringstream in(read_file(dir / "n.csv"));
  std::string line;
  int i = 0;
  for (; std::getline(in, line); ++i) {
    char* end = nullptr;
    EXPECT_EQ(std::strtod(line.c_str(), &end), kAwkward * i) << "reads back exactly: " << line;
    ASSERT_EQ(*end, ',') << line;
    EXPECT_EQ(std::string(end + 1), std::to_string(-i));
  }
  EXPECT_EQ(i, 50);
}

TEST(OutputFiles, OutputDirThatIsAFileIsAnOutputError) {
  TempDir dir;
  const auto file = dir.write("plain", "x");
  OutputDir out(file, nullptr);
  try {
    out.write_file("a.csv", "data");
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(OutputFiles, FinalNameTakenByADirectoryFailsAndLeavesNoTemporary) {
  TempDir dir;
  std::filesystem::create_directory(dir / "a.csv");
  OutputDir out(dir.path(), nullptr);
  AtomicFile f = out.open("a.csv");
  f.write("data");
  try {
    f.commit();
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(dir.path()), 1);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a.csv"));
}

}  // namespace
}  // namespace hexaglide::app
