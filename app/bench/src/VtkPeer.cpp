#include "bench/VtkPeer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/Error.h"

#ifdef DIAPHANE_BENCH_HAVE_VTK
#include <X11/Xlib.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#endif

namespace diaphane::bench {

#ifdef DIAPHANE_BENCH_HAVE_VTK
namespace {

// Samples of the classification handed to VTK's transfer functions.
constexpr int kTransferSamples = 1024;

int vtkTypeOf(ScalarType t) {
    switch (t) {
        case ScalarType::UInt8:
            return VTK_UNSIGNED_CHAR;
        case ScalarType::Int16:
            return VTK_SHORT;
        case ScalarType::UInt16:
            return VTK_UNSIGNED_SHORT;
        case ScalarType::Float32:
            return VTK_FLOAT;
        case ScalarType::RGB8:
            return VTK_UNSIGNED_CHAR;
    }
    return VTK_FLOAT;
}

}  // namespace

struct VtkPeer::Impl {
    VtkMapper mapper = VtkMapper::Gpu;
    bool shaded = false;
    int width = 0, height = 0;
    vtkSmartPointer<vtkImageData> image;
    vtkSmartPointer<vtkVolume> volume;
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkRenderWindow> window;
    vtkSmartPointer<vtkPiecewiseFunction> opacity;
    vtkSmartPointer<vtkColorTransferFunction> color;
    std::shared_ptr<const Volume> source;  ///< colour volumes: re-baked on a classification edit

    // The classification as VTK's transfer functions (and, for colour, the baked RGBA).
    void classify(const Classification& classification, glm::vec3 radiance) {
        const Volume& v = *source;
        const double unit = classification.referenceStepMm();
        opacity->RemoveAllPoints();
        color->RemoveAllPoints();
        if (v.isColor()) {
            // RGB = linear data colour x material colour (per voxel, before interpolation), A =
            // the luminance the classification reads.
            auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
            const std::uint8_t* in = v.bytes();
            float decode[256];
            for (int k = 0; k < 256; ++k) decode[k] = srgbDecode(float(k) / 255.0f);
            for (std::size_t i = 0; i < v.voxelCount(); ++i) {
                const float lum = v.scalarAt(i);
                // The table, as a VTK user would bake with a lookup table (exact evaluation per
                // voxel made a colour edit take seconds).
                const Optics o = classification.lookup(lum);
                for (int c = 0; c < 3; ++c) {
                    const float linear = decode[in[3 * i + c]];
                    out[4 * i + c] = static_cast<unsigned char>(std::lround(
                        std::clamp(linear * o.color[c] * radiance[c], 0.0f, 1.0f) * 255));
                }
                out[4 * i + 3] =
                    static_cast<unsigned char>(std::lround(std::clamp(lum, 0.0f, 255.0f)));
            }
            image->Modified();
            for (int i = 0; i < kTransferSamples; ++i) {
                const double s = 255.0 * i / (kTransferSamples - 1);
                opacity->AddPoint(
                    s, 1.0 - std::exp(-double(classification.evaluate(s).sigmaT) * unit));
            }
            return;
        }
        const glm::dvec2 range = v.valueRange();
        for (int i = 0; i < kTransferSamples; ++i) {
            const double s = range.x + (range.y - range.x) * i / (kTransferSamples - 1);
            const Optics o = classification.evaluate(s);
            opacity->AddPoint(s, 1.0 - std::exp(-double(o.sigmaT) * unit));
            color->AddRGBPoint(s, o.color.r * radiance.r, o.color.g * radiance.g,
                               o.color.b * radiance.b);
        }
    }

    void light(const Lighting& lighting, const glm::dvec3& target) {
        renderer->RemoveAllLights();
        for (const Light& l : lighting.lights) {
            vtkNew<vtkLight> light;
            light->SetLightTypeToSceneLight();
            light->SetColor(l.color.r, l.color.g, l.color.b);
            light->SetIntensity(l.intensity);
            if (l.type == LightType::Directional) {
                light->SetPositional(0);
                const glm::dvec3 p = target + 1000.0 * l.direction;
                light->SetPosition(p.x, p.y, p.z);
                light->SetFocalPoint(target.x, target.y, target.z);
            } else {
                light->SetPositional(1);
                light->SetConeAngle(180.0);
                light->SetPosition(l.position.x, l.position.y, l.position.z);
            }
            renderer->AddLight(light);
        }
    }

    void setCamera(const Camera& c) {
        vtkCamera* cam = renderer->GetActiveCamera();
        const glm::dvec3 eye = c.eye(), up = c.up();
        cam->SetPosition(eye.x, eye.y, eye.z);
        cam->SetFocalPoint(c.target.x, c.target.y, c.target.z);
        cam->SetViewUp(up.x, up.y, up.z);
        cam->SetViewAngle(c.fovYDeg);
        cam->SetParallelProjection(c.projection == Projection::Orthographic ? 1 : 0);
        cam->SetParallelScale(0.5 * c.orthoHeight);
        renderer->ResetCameraClippingRange();
    }
};

bool VtkPeer::available(std::string* why) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
        if (why) *why = "no X display (DISPLAY is unset; run under xvfb-run -a)";
        return false;
    }
    // VTK's X render window aborts the process without a server: ask first.
    Display* d = XOpenDisplay(nullptr);
    if (!d) {
        if (why) *why = std::string("cannot open X display '") + display + "'";
        return false;
    }
    XCloseDisplay(d);
    return true;
}

VtkPeer::VtkPeer(const Scene& scene, const Classification& classification, int width, int height,
                 VtkMapper mapper, bool shaded, double stepMm, int threads)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.mapper = mapper;
    m.shaded = shaded;
    m.width = width;
    m.height = height;
    const Volume& v = *scene.volume;
    const glm::ivec3 d = v.dims();
    const double unit = classification.referenceStepMm();
    const glm::vec3 radiance =
        scene.lighting.lights.empty() ? glm::vec3(1.0f) : scene.lighting.lights[0].radiance();

    // The grid in voxel-axis millimetres; the volume's placement goes in the user matrix.
    m.image = vtkSmartPointer<vtkImageData>::New();
    m.image->SetDimensions(d.x, d.y, d.z);
    m.image->SetSpacing(v.spacing().x, v.spacing().y, v.spacing().z);
    m.image->SetOrigin(0.0, 0.0, 0.0);
    m.opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    m.color = vtkSmartPointer<vtkColorTransferFunction>::New();
    m.source = scene.volume;
    if (v.isColor()) {
        m.image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    } else {
        m.image->AllocateScalars(vtkTypeOf(v.type()), 1);
        std::memcpy(m.image->GetScalarPointer(), v.bytes(), v.byteCount());
    }
    m.classify(classification, radiance);
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(m.opacity);
    if (!v.isColor()) property->SetColor(m.color);
    property->SetIndependentComponents(v.isColor() ? 0 : 1);
    property->SetScalarOpacityUnitDistance(unit);
    property->SetInterpolationTypeToLinear();
    property->SetShade(shaded ? 1 : 0);
    property->SetAmbient(0.0);
    property->SetDiffuse(1.0);
    property->SetSpecular(0.25);
    property->SetSpecularPower(32.0);

    m.volume = vtkSmartPointer<vtkVolume>::New();
    m.volume->SetProperty(property);
    vtkNew<vtkMatrix4x4> placement;
    const glm::dmat3 dir = v.direction();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) placement->SetElement(r, c, dir[c][r]);
        placement->SetElement(r, 3, v.origin()[r]);
    }
    m.volume->SetUserMatrix(placement);

    if (mapper == VtkMapper::Gpu) {
        vtkNew<vtkGPUVolumeRayCastMapper> gpu;
        gpu->SetInputData(m.image);
        gpu->SetBlendModeToComposite();
        gpu->SetAutoAdjustSampleDistances(0);
        gpu->SetLockSampleDistanceToInputSpacing(0);
        gpu->SetSampleDistance(float(stepMm));
        gpu->SetImageSampleDistance(1.0f);
        gpu->SetUseJittering(1);
        m.volume->SetMapper(gpu);
    } else {
        vtkNew<vtkFixedPointVolumeRayCastMapper> cpu;
        cpu->SetInputData(m.image);
        cpu->SetBlendModeToComposite();
        cpu->SetAutoAdjustSampleDistances(0);
        cpu->SetLockSampleDistanceToInputSpacing(0);
        cpu->SetSampleDistance(float(stepMm));
        cpu->SetInteractiveSampleDistance(float(stepMm));
        cpu->SetImageSampleDistance(1.0f);
        if (threads > 0) cpu->SetNumberOfThreads(threads);
        m.volume->SetMapper(cpu);
    }

    m.renderer = vtkSmartPointer<vtkRenderer>::New();
    m.renderer->SetBackground(0.0, 0.0, 0.0);
    m.renderer->AddVolume(m.volume);
    m.renderer->AutomaticLightCreationOff();
    m.renderer->RemoveAllLights();
    m.light(scene.lighting, scene.camera.target);
    m.window = vtkSmartPointer<vtkRenderWindow>::New();
    m.window->SetOffScreenRendering(1);
    m.window->SetMultiSamples(0);
    m.window->SetSize(width, height);
    m.window->AddRenderer(m.renderer);
    m.window->SetDesiredUpdateRate(0.0001);  // no interactive downsampling
    m.setCamera(scene.camera);
    m.window->Render();
    if (mapper == VtkMapper::Gpu) {
        auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(m.volume->GetMapper());
        if (!gpu->IsRenderSupported(m.window, property)) {
            throw Error("vtkGPUVolumeRayCastMapper", "not supported by this OpenGL context");
        }
    }
}

VtkPeer::~VtkPeer() = default;

std::string VtkPeer::name() const {
    return std::string(impl_->mapper == VtkMapper::Gpu ? "vtk-gpu" : "vtk-cpu") +
           (impl_->shaded ? "-shaded" : "");
}

std::string VtkPeer::description() const {
    if (impl_->mapper == VtkMapper::Cpu) return "vtkFixedPointVolumeRayCastMapper (CPU)";
    std::string gl;
    if (auto* w = vtkOpenGLRenderWindow::SafeDownCast(impl_->window)) {
        const char* info = w->ReportCapabilities();
        if (info) {
            // "OpenGL renderer string:  llvmpipe (...)"
            const std::string s(info);
            const auto at = s.find("OpenGL renderer string:");
            if (at != std::string::npos) {
                const auto start = s.find_first_not_of(' ', at + 23);
                gl = s.substr(start, s.find('\n', start) - start);
            }
        }
    }
    return "vtkGPUVolumeRayCastMapper" + (gl.empty() ? std::string() : " (" + gl + ")");
}

void VtkPeer::setClassification(const Classification& classification, const Lighting& lighting) {
    impl_->classify(classification,
                    lighting.lights.empty() ? glm::vec3(1.0f) : lighting.lights[0].radiance());
}

void VtkPeer::setLighting(const Lighting& lighting, const glm::dvec3& target) {
    impl_->light(lighting, target);
}

double VtkPeer::dataBytes() const { return double(impl_->image->GetActualMemorySize()) * 1024.0; }

void VtkPeer::renderFrame(const Camera& camera) {
    impl_->setCamera(camera);
    impl_->window->Render();
    impl_->window->WaitForCompletion();
}

Image VtkPeer::render(const Camera& camera) {
    renderFrame(camera);
    Impl& m = *impl_;
    vtkNew<vtkUnsignedCharArray> rgba;
    m.window->GetRGBACharPixelData(0, 0, m.width - 1, m.height - 1, 0, rgba);
    Image out(m.width, m.height);
    if (rgba->GetNumberOfTuples() < vtkIdType(m.width) * m.height) return out;
    const unsigned char* p = rgba->GetPointer(0);
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const unsigned char* q = p + 4 * (std::size_t(m.height - 1 - y) * m.width + x);
            out.at(x, y) = glm::vec4(q[0], q[1], q[2], q[3]) / 255.0f;
        }
    return out;
}

#else  // no VTK in this build

struct VtkPeer::Impl {};

bool VtkPeer::available(std::string* why) {
    if (why) *why = "this build has no VTK (libvtk9-dev not found at configure time)";
    return false;
}

VtkPeer::VtkPeer(const Scene&, const Classification&, int, int, VtkMapper, bool, double, int) {
    throw Error("VTK peers", "this build has no VTK");
}
VtkPeer::~VtkPeer() = default;
std::string VtkPeer::name() const { return "vtk"; }
std::string VtkPeer::description() const { return "unavailable"; }
void VtkPeer::setClassification(const Classification&, const Lighting&) {}
void VtkPeer::setLighting(const Lighting&, const glm::dvec3&) {}
double VtkPeer::dataBytes() const { return 0.0; }
void VtkPeer::renderFrame(const Camera&) {}
Image VtkPeer::render(const Camera&) { return Image(); }

#endif

}  // namespace diaphane::bench
