// samplemap/version.h, generated from the project's version.
#include <gtest/gtest.h>

#include <string>

#include "samplemap/samplemap.h"

TEST(Version, TheStringIsTheThreeNumbers) {
    const std::string numbers = std::to_string(SAMPLEMAP_VERSION_MAJOR) + "." +
                                std::to_string(SAMPLEMAP_VERSION_MINOR) + "." +
                                std::to_string(SAMPLEMAP_VERSION_PATCH);
    EXPECT_EQ(SAMPLEMAP_VERSION_STRING, numbers);
}
