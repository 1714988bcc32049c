#pragma once
// The benchmark's real-size scenes (`diaphane-cli bench --real`): the volumes clinicians open,
// at the size they come in, each loaded through io::loadVolume and classified by the preset
// io::buildScene picks for it (the same for every method and for VTK):
//
//   lidc-chest     LIDC-IDRI-0314 chest CT, 512x512x48 int16 (DICOM, 48 files)
//   totalseg-ct    TotalSegmentator example CT, 512x512x20 (DICOM, JPEG 2000 lossless)
//   cthead         Stanford CT head, 256x256x113 int16 big endian (NRRD header, 113 raw files)
//   vh-colour      a colour stack ASSEMBLED from one Visible Human Female cryosection
//                  (avf1432a.png): the section, background masked and box-filtered 4x to
//                  512x304, repeated over 192 slices, each scaled about the image centre by an
//                  ellipsoidal profile. Real colours and texture, synthetic along z.
//
// resampledTo() makes the 512^3 version of any of them (trilinear, cell-centred, same physical
// box), to show how the costs grow with the voxel count.

#include <functional>
#include <string>
#include <vector>

#include "bench/BenchScenes.h"

namespace diaphane::bench {

struct RealSceneOptions {
    std::string dataRoot;  ///< ../shared/data
    /// Where the assembled colour stack is written (PNG slices), once.
    std::string workDir;
    /// Scene ids to make (empty: all).
    std::vector<std::string> only;
    int threads = 0;  ///< loader threads
};

struct RealScene {
    BenchScene bench;
    std::string source;        ///< the path loaded
    std::string format;        ///< "DICOM, JPEG 2000 lossless", "NRRD + raw", "PNG slice stack"
    double loadMs = 0.0;       ///< io::loadVolume, wall time
    double sourceBytes = 0.0;  ///< bytes of the files read
    /// The DICOM files of the series (for DCMTK's decode of the same files); empty otherwise.
    std::vector<std::string> dicomFiles;
    /// What dicomFiles are when they are not the files loaded ("the decompressed copy ...").
    std::string dicomNote;
    /// Loads the files again as the first load did (io::loadVolume), the volume discarded;
    /// returns the wall time, ms.
    std::function<double()> reload;
};

/// The real scenes whose data is there; those that are not are left out with a note saying why.
std::vector<RealScene> makeRealScenes(const RealSceneOptions& options,
                                      std::vector<std::string>& notes);

/// The scene with its volume resampled to n x n x n voxels over the same physical box
/// (trilinear, cell-centred: output voxel i samples input coordinate (i + 0.5) d / n - 0.5,
/// clamped at the edges; integer types rounded, colour per channel). Same materials, light and
/// camera framing; id gains "@512".
BenchScene resampledTo(const BenchScene& scene, int n);

}  // namespace diaphane::bench
