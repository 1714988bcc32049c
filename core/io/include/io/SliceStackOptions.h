#pragma once
// Options of a colour or greyscale slice stack (Visible Human / Visible Korean cryosections,
// CT exported as PNG).

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace diaphane::io {

struct SliceStackOptions {
    /// Set embedding background (blue gel, film border, scale and labels around the body) to
    /// black, so that it classifies as empty; colour slices only.
    bool maskBackground = false;
    /// Anatomical directions of the image's right (i), down (j) and next-slice (k) axes, as three
    /// letters of L/R, P/A, S/I: "LPS" (the default) is DICOM's axial convention, first slice
    /// most inferior; a head-to-feet stack photographed from above with posterior at the top is
    /// "LAI".
    std::string orientation = "LPS";
    /// Optional segmentation stack: a folder or file list with one image per slice, the same
    /// size as the slices. Colour images are mapped through the label table; greyscale images
    /// hold the label index.
    std::string segmentationPath;
    std::vector<std::string> segmentationFiles;
    /// Label table for the segmentation (see LabelTable); empty: look for labels.tsv or
    /// labels.txt next to the segmentation, else number the labels.
    std::string labelTablePath;
};

}  // namespace diaphane::io
