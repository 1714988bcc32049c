#pragma once
// VTK's volume ray casters as peers, timed in the same run on the same volume, classification
// and image size: vtkGPUVolumeRayCastMapper (OpenGL, here Mesa llvmpipe) and
// vtkFixedPointVolumeRayCastMapper (CPU, multithreaded), shaded and unshaded.
//
// The classification is handed over as VTK's own transfer functions: opacity per unit distance
// ds_ref, 1 - exp(-sigma_t ds_ref), with ScalarOpacityUnitDistance = ds_ref so VTK's opacity
// correction matches ours; colour = scattering albedo x light radiance. Shaded rows use VTK's
// gradient lighting with our light (ambient 0, diffuse 1, specular 0.25, power 32). Colour
// volumes go as four dependent components: RGB baked from the data colour times the material
// colour, A the luminance the classification reads.
//
// VTK's OpenGL needs an X display (run under `xvfb-run -a`); without one, or without VTK in the
// build, available() is false with the reason, and no row is made up.

#include <memory>
#include <string>

#include "core/Camera.h"
#include "core/Classification.h"
#include "core/Image.h"
#include "core/Scene.h"

namespace diaphane::bench {

enum class VtkMapper { Gpu, Cpu };

class VtkPeer {
public:
    /// Whether VTK peers can run here; *why says why not.
    static bool available(std::string* why);

    /// stepMm: the ray step of our renderers, used as VTK's sample distance.
    VtkPeer(const Scene& scene, const Classification& classification, int width, int height,
            VtkMapper mapper, bool shaded, double stepMm, int threads);
    ~VtkPeer();
    VtkPeer(const VtkPeer&) = delete;
    VtkPeer& operator=(const VtkPeer&) = delete;

    /// vtk-gpu, vtk-gpu-shaded, vtk-cpu, vtk-cpu-shaded.
    std::string name() const;
    /// The mapper class and, for the GPU mapper, the GL renderer.
    std::string description() const;

    /// A material edit as a VTK user makes it: new transfer functions (colour volumes: the RGBA
    /// re-baked), the radiance of the lighting's first light folded in as at construction.
    void setClassification(const Classification& classification, const Lighting& lighting);
    /// A light change: VTK's lights replaced (directional lights aim at target).
    void setLighting(const Lighting& lighting, const glm::dvec3& target);
    /// Bytes of the vtkImageData handed to the mapper (its own tables are not counted).
    double dataBytes() const;

    /// Renders one frame and waits for it to finish (the timed unit).
    void renderFrame(const Camera& camera);
    /// Renders and reads the frame back: linear RGB as VTK composited it (8-bit framebuffer).
    Image render(const Camera& camera);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace diaphane::bench
