// Output files are written whole or not at all, announced, and listed (docs/interface.md "Files").
#include "output/output_files.hpp"

#include <cstdlib>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <gtest/gtest.h>

#include "exit_status.hpp"
#include "temp_dir.hpp"

namespace hexaglide::app {
namespace {

using testing::entries;
using testing::names_in;
using testing::read_file;
using testing::TempDir;

TEST(OutputFiles, CommittedFileIsWholeAnnouncedAndListed) {
  TempDir dir;
  std::ostringstream announce;
  OutputDir out(dir / "new/sub", &announce);  // created on demand
  out.write_file("a.csv", "t,x\n0,1\n");
  const auto path = dir / "new/sub/a.csv";
  EXPECT_EQ(read_file(path), "t,x\n0,1\n");
  EXPECT_EQ(announce.str(), "") << "announced once the command is done, after its report";
  out.announce_written();
  EXPECT_EQ(announce.str(), "Wrote " + path.string() + "\n");
  EXPECT_EQ(out.written(), (std::vector<std::string>{path.string()}));
  EXPECT_EQ(entries(dir / "new/sub"), 1);  // no temporary file left
}

// The report first, the files last: whatever a command prints after writing a file comes
// before its `Wrote` line, also when the command fails (docs/interface.md "Files").
TEST(OutputFiles, TheWroteLinesComeAfterTheReportInTheOrderWritten) {
  TempDir dir;
  std::ostringstream out_stream;
  OutputDir out(dir.path(), &out_stream);
  EXPECT_THROW(announcing_written(out,
                                  [&]() -> int {
                                    out.write_file("b.csv", "1\n");
                                    out_stream << "report\n";
                                    out.write_file("a.csv", "2\n");
                                    throw std::runtime_error("failed after writing");
                                  }),
               std::runtime_error);
  EXPECT_EQ(out_stream.str(),
            "report\nWrote " + (dir / "b.csv").string() + "\nWrote " + (dir / "a.csv").string() + "\n");
  const std::string once = out_stream.str();
  out.announce_written();
  EXPECT_EQ(out_stream.str(), once) << "each file announced once";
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

bool is_frame(std::string_view name) { return name.starts_with("frame_"); }

TEST(OutputFolder, ANewFolderAppearsWholeAndIsAnnouncedInOneLine) {
  TempDir dir;
  std::ostringstream announce;
  OutputDir out(dir / "out", &announce);
  AtomicFolder folder = out.open_folder("video");
  folder.write_file("frame_1.png", "one");
  folder.write_file("frame_2.png", "two");
  EXPECT_FALSE(std::filesystem::exists(dir / "out/video")) << "nothing in place before commit";
  EXPECT_EQ(folder.commit(is_frame, "the frames"), 0);
  out.announce_written();
  EXPECT_EQ(announce.str(), "Wrote the frames\n");
  EXPECT_EQ(out.written(), (std::vector<std::string>{(dir / "out/video/frame_1.png").string(),
                                                     (dir / "out/video/frame_2.png").string()}));
  EXPECT_EQ(names_in(dir / "out"), (std::set<std::string>{"video"}));
  EXPECT_EQ(names_in(dir / "out/video"), (std::set<std::string>{"frame_1.png", "frame_2.png"}));
  EXPECT_EQ(read_file(dir / "out/video/frame_2.png"), "two");
}

TEST(OutputFolder, ReplacingKeepsTheUsersFilesAndDropsTheEarlierFrames) {
  TempDir dir;
  std::filesystem::create_directories(dir / "video");
  dir.write("video/frame_1.png", "old one");
  dir.write("video/frame_7.png", "old seven");
  dir.write("video/notes.txt", "mine");
  std::filesystem::create_directory(dir / "video/sub");
  dir.write("video/sub/more.txt", "also mine");
  OutputDir out(dir.path(), nullptr);
  AtomicFolder folder = out.open_folder("video");
  folder.write_file("frame_1.png", "new one");
  EXPECT_EQ(read_file(dir / "video/frame_1.png"), "old one") << "the old folder stays until commit";
  EXPECT_EQ(folder.commit(is_frame, "x"), 2);
  EXPECT_EQ(names_in(dir / "video"), (std::set<std::string>{"frame_1.png", "notes.txt", "sub"}));
  EXPECT_EQ(read_file(dir / "video/frame_1.png"), "new one");
  EXPECT_EQ(read_file(dir / "video/notes.txt"), "mine");
  EXPECT_EQ(read_file(dir / "video/sub/more.txt"), "also mine");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"video"})) << "no temporary or old folder left";
}

TEST(OutputFolder, AFailureBeforeCommitLeavesTheOldFolderAsItWas) {
  TempDir dir;
  std::filesystem::create_directories(dir / "video");
  dir.write("video/frame_1.png", "old one");
  dir.write("video/frame_2.png", "old two");
  OutputDir out(dir.path(), nullptr);
  {
    AtomicFolder folder = out.open_folder("video");
    folder.write_file("frame_1.png", "new one");
    // A folder where frame 2 must go: its write fails, naming the final path.
    std::filesystem::path temp;
    for (const std::string& name : names_in(dir.path()))
      if (name.starts_with(".video.tmp.")) temp = dir / name;
    ASSERT_FALSE(temp.empty());
    std::filesystem::create_directory(temp / "frame_2.png");
    try {
      folder.write_file("frame_2.png", "new two");
      FAIL() << "no exception";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find((dir / "video/frame_2.png").string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"video"}));
  EXPECT_EQ(names_in(dir / "video"), (std::set<std::string>{"frame_1.png", "frame_2.png"}));
  EXPECT_EQ(read_file(dir / "video/frame_1.png"), "old one");
  EXPECT_EQ(read_file(dir / "video/frame_2.png"), "old two");
  EXPECT_TRUE(out.written().empty());
}

TEST(OutputFolder, AFileInTheFoldersPlaceIsAnOutputError) {
  TempDir dir;
  dir.write("video", "a file, not a folder");
  OutputDir out(dir.path(), nullptr);
  {
    AtomicFolder folder = out.open_folder("video");
    folder.write_file("frame_1.png", "one");
    EXPECT_THROW(folder.commit(is_frame, "x"), OutputError);
  }
  EXPECT_EQ(read_file(dir / "video"), "a file, not a folder");
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"video"})) << "the temporary folder is gone";
}

}  // namespace
}  // namespace hexaglide::app
