// docs/integration.md shows the C example verbatim: the code a reader copies is the code the tests build and run.
#include <gtest/gtest.h>

#include "test_support.h"

TEST(IntegrationDoc, ShowsTheBuiltCExampleVerbatim) {
    const std::string doc = foldvr::test::readFile(foldvr::test::sourcePath("docs/integration.md"));
    const std::string example = foldvr::test::readFile(foldvr::test::sourcePath("runtime/examples/minimal_player.c"));
    ASSERT_GT(example.size(), 500u);
    EXPECT_NE(doc.find("```c\n" + example + "```"), std::string::npos) << "update docs/integration.md from the example";
}
