#pragma once
// What the GL tests share: a fresh headless OpenGL 4.5 context per test (skipping, with the
// reason, where none exists) and image comparison against the CPU reference.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/Image.h"
#include "render/EglOffscreenContext.h"

namespace diaphane::test {

/// A test with its own current EGL context; skips when no OpenGL 4.5 core context exists.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override { context_.reset(); }
    std::unique_ptr<render::EglOffscreenContext> context_;
};

struct ImageDifference {
    double rmse = 0.0;           ///< over RGBA, linear
    double maxDifference = 0.0;  ///< largest channel difference, linear
};

/// Compares the GPU image with the CPU reference, prints both measures under `name`, and on
/// failure of either tolerance writes name-actual/-expected/-diff PNGs.
ImageDifference expectImagesClose(const std::string& name, const Image& gpu, const Image& cpu,
                                  double rmseTolerance, double maxTolerance);

}  // namespace diaphane::test
