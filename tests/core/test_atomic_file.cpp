#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "foldvr/core/project/atomic_file.h"
#include "foldvr/runtime/errors.h"
#include "test_support.h"

using namespace foldvr;

TEST(AtomicFile, WritesAndReplaces) {
    const auto path = (test::scratchDir() / "file.txt").string();
    writeFileAtomically(path, std::string("first"));
    writeFileAtomically(path, std::string("second"));
    EXPECT_EQ(readWholeFile(path), "second");
}

TEST(AtomicFile, AWriterThatFailsLeavesTheOldFileAndNoTemporary) {
    const auto dir = test::scratchDir();
    const auto path = (dir / "file.txt").string();
    writeFileAtomically(path, std::string("old contents"));
    EXPECT_THROW(writeFileAtomically(path,
                                     [](std::ostream& out) {
                                         out << "half of the new";
                                         throw std::runtime_error("disk on fire");
                                     }),
                 std::runtime_error);
    EXPECT_EQ(readWholeFile(path), "old contents");
    size_t files = 0;
    for (auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);
}

TEST(AtomicFile, AProcessKilledWhileSavingLeavesTheOldFile) {
    const auto path = (test::scratchDir() / "file.txt").string();
    writeFileAtomically(path, std::string("old contents"));
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // Killed from inside the writer: after some bytes went to the temporary, before the rename.
        writeFileAtomically(path, [](std::ostream& out) {
            out << std::string(1 << 20, 'x');
            out.flush();
            ::kill(::getpid(), SIGKILL);
        });
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(readWholeFile(path), "old contents");
}

TEST(AtomicFile, MissingFolderIsAnInputErrorNamingTheFile) {
    try {
        writeFileAtomically("/nonexistent-folder/x.json", std::string("x"));
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "/nonexistent-folder/x.json");
    }
}

TEST(AtomicFile, ReadingAMissingFileNamesIt) {
    try {
        readWholeFile("/nonexistent-file");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "/nonexistent-file");
    }
}
