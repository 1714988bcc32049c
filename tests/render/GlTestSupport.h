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
    double rmse = 0.0;           ///< over RGBA, linear, of the pixels within maxTolerance
    double maxDifference = 0.0;  ///< largest channel difference, linear, over all pixels
    int outliers = 0;            ///< pixels with a channel beyond maxTolerance
    double allRmse = 0.0;        ///< RMSE over every pixel, outliers included
};

/// Compares the GPU image with the CPU reference as Filament's render diffs do: at most
/// outlierFraction of the pixels may have a channel differing by more than maxTolerance, and
/// the other pixels' RMSE must be within rmseTolerance. Prints the measures under `name` and on
/// failure writes name-actual/-expected/-diff PNGs.
ImageDifference expectImagesClose(const std::string& name, const Image& gpu, const Image& cpu,
                                  double rmseTolerance, double maxTolerance,
                                  double outlierFraction = 0.0);

}  // namespace diaphane::test
