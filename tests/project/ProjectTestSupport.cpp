#include "ProjectTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Phantoms.h"

namespace diaphane::test {

namespace fs = std::filesystem;

Project everySettingProject(const std::string& dataDir, bool createFiles) {
    Project p;
    ProjectDataSource& d = p.data;
    d.kind = ProjectDataSource::Kind::Path;
    d.path = (fs::path(dataDir) / "ct").string();
    d.format = "dicom";
    d.seriesUid = "1.2.840.113619.2.55.3.604688119.971.1184.1";
    d.spacing = glm::dvec3(0.7421875, 0.7421875 + 1e-13, 1.0 / 3.0);
    d.orientation = "LAI";
    d.maskBackground = true;
    d.resampleIrregularSpacing = true;
    d.correctGantryTilt = false;
    d.labelsPath = (fs::path(dataDir) / "labels.nrrd").string();
    d.pacs.server = "ORTHANC@pacs.example.org:4242";
    d.pacs.studyUid = "1.2.840.113619.2.55.3.604688119.971.1184";
    d.pacs.seriesUid = d.seriesUid;
    d.axes = *VolumeAxes::fromCode("SRA");
    d.modality = "PT";
    if (createFiles) {
        fs::create_directories(d.path);
        std::ofstream(d.labelsPath) << "x";
    }

    p.transferFunction.setOpacityPoints(
        {{-1000.0, 0.0f}, {-123.456789012345, 0.1f}, {0.1 + 0.2, 1.0f / 3.0f}, {3071.0, 1.0f}});
    p.transferFunction.setColorStops(
        {{-500.25, {0.9f, 0.2f, 0.1f}}, {1.0 / 7.0, {std::nextafter(0.5f, 1.0f), 0.0f, 1.0f}}});

    Material skin;
    skin.name = "skin \"outer\" layer, ü";
    skin.lower = -200.5;
    skin.upper = 100.0 / 3.0;
    skin.edge = 12.125;
    skin.opacity = 0.37f;
    skin.color = {0.95f, 0.7f, 0.61f};
    skin.albedo = 0.93f;
    skin.refractiveIndex = 1.44f;
    skin.visible = false;
    skin.templates = {12, 7, 0.0125f, 4000000000u, 0.3f};
    Material bone = skin;
    bone.name = "bone";
    bone.lower = 300.0;
    bone.upper = 3071.0;
    bone.edge = 0.0;
    bone.visible = true;
    bone.templates.seed = 0;
    p.materials = {skin, bone};

    Light sun;
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::dvec3(0.3, -1.0, 0.7));
    sun.color = {1.0f, 0.9f, 0.8f};
    sun.intensity = 2.5f;
    Light lamp;
    lamp.type = LightType::Point;
    lamp.position = {120.5, -400.25, 1e-3};
    lamp.direction = glm::normalize(glm::dvec3(-1.0, 0.0, 0.0));
    lamp.color = {0.2f, 0.3f, 1.5f};
    lamp.intensity = 7.0f;
    p.lighting.lights = {sun, lamp};
    p.lighting.ambient = {0.05f, 0.06f, 0.07f};

    p.camera.projection = Projection::Orthographic;
    p.camera.target = {1.5, -2.25, 1e-300};
    p.camera.distance = 612.3456789;
    p.camera.azimuthDeg = -123.4;
    p.camera.elevationDeg = 33.3;
    p.camera.fovYDeg = 41.0;
    p.camera.orthoHeight = 287.0 + 1.0 / 3.0;

    RenderSettings& s = p.settings;
    s.method = Method::TemplatesCached;
    s.stepFactor = 0.3;
    s.jitter = false;
    s.emptySpaceSkipping = false;
    s.earlyRayTermination = false;
    s.shadowStepFactor = 1.7;
    s.thinPartMultiple = 5.5f;
    s.earlyPhotonThreshold = 0.031f;
    s.templatesPerSample = 3;
    s.packedTemplates = true;
    s.templateBoundaries = false;
    s.multipleScattering = false;
    s.lightVolume = {4, false, 5};
    s.fluence = {1.5, 4096, 2, 12, 5, false};
    s.clipping.cropEnabled = true;
    s.clipping.cropMin = {-50.0, -std::numeric_limits<double>::infinity(), -10.5};
    s.clipping.cropMax = {60.0, 70.0, std::numeric_limits<double>::infinity()};
    s.clipping.planeEnabled = true;
    s.clipping.planePoint = {1.0, 2.0, 3.0};
    s.clipping.planeNormal = {0.0, 0.6, -0.8};

    p.pathTrace.samplesPerPixel = 333;
    p.pathTrace.seed = 9007199254740993ull;  // 2^53 + 1: not a double
    p.pathTrace.maxDepth = 17;
    p.pathTrace.rouletteDepth = 5;
    p.pathTrace.phaseG = 0.45f;

    p.toneMapping.exposure = 1.75f;
    p.toneMapping.autoExposure = true;
    p.toneMapping.curve = ToneCurve::Reinhard;
    p.toneMapping.background = {0.1f, 0.2f, 0.3f};
    p.toneMapping.transparentBackground = true;

    // Version 3: the slice views, measurements and the scissors' cut.
    SliceViewSettings& sl = p.slices;
    sl.layout = ViewLayout::OneSliceLarge;
    sl.large = SliceOrientation::Coronal;
    sl.convention = DisplayConvention::Neurological;
    sl.hasCursor = true;
    sl.cursor = {1.25, -7.5, 33.0};
    sl.hasWindow = true;
    sl.window = {-600.0, 1500.0};
    sl.overlayOpacity = 0.65f;
    sl.slabMm = 12.0;
    sl.slabMode = SlabMode::Mean;
    sl.view(SliceOrientation::Sagittal) = {2.5, {-3.0, 4.5}};
    p.measurements.rulers.push_back({SliceOrientation::Axial, {1.0, 2.0, 3.0}, {4.0, 6.0, 3.0}});
    p.measurements.rois.push_back(
        {SliceOrientation::Coronal, RoiShape::Rectangle, {0.0, 5.0, 1.0}, {8.0, 5.0, 9.5}});
    auto cut = std::make_shared<CutMask>(glm::ivec3(4, 3, 2));
    cut->set(1, 0, 0, true);
    cut->set(2, 2, 1, true);
    cut->set(3, 2, 1, true);
    p.cut = cut;
    return p;
}

Project smallPhantomProject(Method method, int size) {
    PhantomOptions o;
    o.size = size;
    const Scene scene = makePhantom("head", o);
    Project p;
    p.data.kind = ProjectDataSource::Kind::Phantom;
    p.data.phantom = "head";
    p.data.phantomSize = size;
    p.transferFunction = scene.transferFunction;
    p.materials = scene.materials;
    p.lighting = scene.lighting;
    p.camera = scene.camera;
    p.camera.orbit(30.0, 10.0);
    p.settings.method = method;
    for (Material& m : p.materials) m.templates.count = 2;
    return p;
}

void expectSameProject(const Project& a, const Project& b) {
    EXPECT_EQ(a.data, b.data) << "data";
    EXPECT_EQ(a.transferFunction, b.transferFunction) << "transferFunction";
    EXPECT_EQ(a.materials, b.materials) << "materials";
    EXPECT_EQ(a.lighting, b.lighting) << "lighting";
    EXPECT_EQ(a.camera, b.camera) << "camera";
    EXPECT_EQ(a.slices, b.slices) << "slices";
    EXPECT_EQ(a.measurements, b.measurements) << "measurements";
    EXPECT_EQ(bool(a.cut), bool(b.cut)) << "cut";
    if (a.cut && b.cut) EXPECT_EQ(*a.cut, *b.cut) << "cut";
    const RenderSettings &s = a.settings, &t = b.settings;
    EXPECT_EQ(s.method, t.method);
    EXPECT_EQ(s.stepFactor, t.stepFactor);
    EXPECT_EQ(s.jitter, t.jitter);
    EXPECT_EQ(s.emptySpaceSkipping, t.emptySpaceSkipping);
    EXPECT_EQ(s.earlyRayTermination, t.earlyRayTermination);
    EXPECT_EQ(s.shadowStepFactor, t.shadowStepFactor);
    EXPECT_EQ(s.thinPartMultiple, t.thinPartMultiple);
    EXPECT_EQ(s.earlyPhotonThreshold, t.earlyPhotonThreshold);
    EXPECT_EQ(s.templatesPerSample, t.templatesPerSample);
    EXPECT_EQ(s.packedTemplates, t.packedTemplates);
    EXPECT_EQ(s.templateBoundaries, t.templateBoundaries);
    EXPECT_EQ(s.multipleScattering, t.multipleScattering);
    EXPECT_EQ(s.lightVolume, t.lightVolume);
    EXPECT_EQ(s.fluence, t.fluence);
    EXPECT_EQ(s.clipping, t.clipping);
    EXPECT_EQ(a.pathTrace.samplesPerPixel, b.pathTrace.samplesPerPixel);
    EXPECT_EQ(a.pathTrace.seed, b.pathTrace.seed);
    EXPECT_EQ(a.pathTrace.maxDepth, b.pathTrace.maxDepth);
    EXPECT_EQ(a.pathTrace.rouletteDepth, b.pathTrace.rouletteDepth);
    EXPECT_EQ(a.pathTrace.phaseG, b.pathTrace.phaseG);
    EXPECT_EQ(a.toneMapping.exposure, b.toneMapping.exposure);
    EXPECT_EQ(a.toneMapping.autoExposure, b.toneMapping.autoExposure);
    EXPECT_EQ(a.toneMapping.curve, b.toneMapping.curve);
    EXPECT_EQ(a.toneMapping.background, b.toneMapping.background);
    EXPECT_EQ(a.toneMapping.transparentBackground, b.toneMapping.transparentBackground);
}

std::string exampleProjectPath() {
    return std::string(DIAPHANE_SOURCE_DIR) + "/tests/project/data/head-templates.diaphane";
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

int folderEntriesCount(const std::string& folder) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
    return n;
}

}  // namespace diaphane::test
