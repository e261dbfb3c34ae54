// The emulated boards' stable paths: replaced atomically, removed only by their owner.
#include <gtest/gtest.h>
#include <limits.h>
#include <unistd.h>

#include <string>

#include "sign_hand/actuate/pty_link.h"
#include "test_util.h"

using namespace sign_hand::actuate;
using sign_hand::test::tempPath;

namespace {

std::string linkTarget(const std::string& link) {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink(link.c_str(), buf, sizeof(buf) - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

bool exists(const std::string& link) {
  return ::access(link.c_str(), F_OK) == 0 || !linkTarget(link).empty();
}

}  // namespace

TEST(PtyLink, ReplacesALeftOverLinkAndLeavesNoTemporary) {
  const std::string link = tempPath("pty_link");
  ::unlink(link.c_str());
  std::string error;
  ASSERT_TRUE(replaceSymlink("/dev/pts/old", link, error)) << error;  // a crashed run's link
  ASSERT_TRUE(replaceSymlink("/dev/pts/new", link, error)) << error;
  EXPECT_EQ(linkTarget(link), "/dev/pts/new");
  EXPECT_FALSE(exists(link + ".tmp" + std::to_string(::getpid())));
  ::unlink(link.c_str());
}

TEST(PtyLink, FailureNamesTheLinkAndTheTarget) {
  std::string error;
  EXPECT_FALSE(replaceSymlink("/dev/pts/7", "/nonexistent_dir/sign_hand_link", error));
  EXPECT_NE(error.find("/nonexistent_dir/sign_hand_link"), std::string::npos) << error;
  EXPECT_NE(error.find("/dev/pts/7"), std::string::npos) << error;
}

TEST(PtyLink, RemovesOnlyItsOwnLink) {
  const std::string link = tempPath("pty_link_owned");
  std::string error;
  ASSERT_TRUE(replaceSymlink("/dev/pts/1", link, error)) << error;
  ASSERT_TRUE(replaceSymlink("/dev/pts/2", link, error)) << error;  // another emulator took it
  removeSymlinkTo(link, "/dev/pts/1");
  EXPECT_EQ(linkTarget(link), "/dev/pts/2");
  removeSymlinkTo(link, "/dev/pts/2");
  EXPECT_FALSE(exists(link));
}
