// The shader files themselves: every file on disk is embedded and used, glslangValidator accepts
// every stage, the constants equal the C++ ones, and every program compiles and links on the
// real Mesa context with the uniform blocks and bindings the C++ side assumes.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "GlTestSupport.h"
#include "core/Classification.h"
#include "core/RenderSettings.h"
#include "render/GlDebugLog.h"
#include "render/GlProgram.h"
#include "render/GpuError.h"
#include "render/GpuPrograms.h"
#include "render/ShaderBlocks.h"
#include "render/ShaderSource.h"
#include "support/TestSupport.h"

namespace diaphane {
namespace {

using namespace render;

test::CommandResult run(const std::string& command) {
    return diaphane::test::runCommand(command + " 2>&1");
}

std::set<std::string> stageFilesOfPrograms() {
    std::set<std::string> s;
    for (const GpuProgramSpec& p : GpuPrograms::specs())
        s.insert(p.stageFiles.begin(), p.stageFiles.end());
    return s;
}

TEST(Shaders, EveryFileInResourcesIsEmbeddedAndEveryEmbeddedFileIsUsed) {
    std::set<std::string> onDisk;
    for (const auto& e : std::filesystem::directory_iterator(DIAPHANE_SHADER_DIR)) {
        onDisk.insert(e.path().filename().string());
    }
    const std::vector<std::string> names = shaderFileNames();
    const std::set<std::string> embedded(names.begin(), names.end());
    EXPECT_EQ(onDisk, embedded) << "resources/shaders and DIAPHANE_SHADER_FILES differ";

    // Every stage file belongs to a program, and every include is reached from one, so the
    // glslangValidator and compile tests below see every line of GLSL.
    const std::set<std::string> stages = stageFilesOfPrograms();
    std::set<std::string> reached;
    for (const std::string& stage : stages) {
        const ExpandedShader e = expandShader(stage);
        reached.insert(e.files.begin(), e.files.end());
    }
    for (const std::string& name : embedded) {
        EXPECT_TRUE(reached.count(name)) << name << " is not used by any program";
    }
}

TEST(Shaders, IncludesExpandOnceWithLineDirectives) {
    const ExpandedShader e = expandShader("raycast_shadow.frag");
    ASSERT_GE(e.files.size(), 5u);
    EXPECT_EQ(e.files[0], "raycast_shadow.frag");
    EXPECT_EQ(e.text.rfind("#version 450 core\n", 0), 0u) << "the #version line must stay first";
    // volume.glsl is reached through several includes but appears once.
    std::size_t count = 0;
    for (std::size_t p = 0; (p = e.text.find("float scalar(vec3 voxel)", p)) != std::string::npos;
         ++p) {
        ++count;
    }
    EXPECT_EQ(count, 1u);
    EXPECT_EQ(e.text.find("#include"), std::string::npos);
    // Source string numbers name the files in compiler messages.
    EXPECT_NE(e.text.find("#line 1 1\n"), std::string::npos);
    EXPECT_NE(describeSources(e).find("1 = " + e.files[1]), std::string::npos);
    EXPECT_THROW(expandShader("no_such_file.frag"), GpuError);
}

TEST(Shaders, GlslangValidatorAcceptsEveryStage) {
    const std::string validator = DIAPHANE_GLSLANG_VALIDATOR;
    if (validator.empty() || validator.find("NOTFOUND") != std::string::npos) {
        GTEST_SKIP() << "glslangValidator not found (Debian package glslang-tools)";
    }
    const std::string dir = test::makeTempDir("diaphane-glslang");
    for (const std::string& stage : stageFilesOfPrograms()) {
        // The expanded text, under the stage's own name: glslangValidator takes the stage from
        // the extension, and its messages use the #line source numbers of describeSources().
        const ExpandedShader e = expandShader(stage);
        const std::string path = dir + "/" + stage;
        std::ofstream(path) << e.text;
        const auto r = run("'" + validator + "' '" + path + "'");
        EXPECT_EQ(r.exitCode, 0) << stage << " (" << describeSources(e) << "):\n" << r.output;
    }
}

TEST(Shaders, ConstantsEqualTheCppOnes) {
    const std::map<std::string, double> expected = {
        {"kTerminationTransmittance", raycast::kTerminationTransmittance},
        {"kPhongDiffuse", raycast::kPhongDiffuse},
        {"kPhongSpecular", raycast::kPhongSpecular},
        {"kPhongShininess", raycast::kPhongShininess},
        {"kGradientLow", raycast::kGradientLow},
        {"kGradientHigh", raycast::kGradientHigh},
        {"kTableSize", Classification::kTableSize},
        {"kMaxLights", kMaxLights},
        {"kRotations", templates::kRotations},
        {"kChoiceCellsPerVoxel", templates::kChoiceCellsPerVoxel},
    };
    const std::string text(shaderFileText("constants.glsl"));
    const std::regex decl(R"(const\s+(float|int)\s+(\w+)\s*=\s*([^;]+);)");
    std::map<std::string, std::string> found;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), decl);
         it != std::sregex_iterator(); ++it) {
        found[(*it)[2]] = (*it)[3];
    }
    for (const auto& [name, value] : expected) {
        ASSERT_TRUE(found.count(name)) << name << " missing from constants.glsl";
        EXPECT_FLOAT_EQ(float(std::stod(found[name])), float(value)) << name;
    }
}

class ShadersOnContext : public test::GlTest {};

TEST_F(ShadersOnContext, EveryProgramCompilesAndLinks) {
    GlDebugLog log;
    for (const GpuProgramSpec& spec : GpuPrograms::specs()) {
        try {
            const GlProgram p = GlProgram::fromFiles(spec.stageFiles);
            EXPECT_TRUE(p) << spec.name;
        } catch (const GpuError& e) {
            ADD_FAILURE() << spec.name << ": " << e.what();
        }
    }
    EXPECT_EQ(log.errorCount(), 0) << log.errorText(0);
}

// The std140 sizes the compiler chose equal the C++ mirrors, and each block and sampler sits on
// the binding the C++ side binds.
TEST_F(ShadersOnContext, BlocksAndBindingsMatchTheCppSide) {
    GpuPrograms programs;
    const GlProgram& p = programs.get("raycast_shadow");
    EXPECT_EQ(p.blockSize(GL_UNIFORM_BLOCK, "FrameBlock"), int(sizeof(FrameBlock)));
    EXPECT_EQ(p.blockSize(GL_UNIFORM_BLOCK, "VolumeBlock"), int(sizeof(VolumeBlock)));
    EXPECT_EQ(p.blockSize(GL_UNIFORM_BLOCK, "LightingBlock"), int(sizeof(LightingBlock)));
    EXPECT_EQ(p.blockSize(GL_UNIFORM_BLOCK, "ClassificationBlock"),
              int(sizeof(ClassificationBlock)));
    // std430 storage blocks may be padded at the end (Mesa rounds to 16 bytes).
    EXPECT_GE(p.blockSize(GL_SHADER_STORAGE_BLOCK, "RayStatsBlock"), int(sizeof(RayStatsBlock)));

    auto blockBinding = [&](GLenum interface, const char* name) {
        const GLuint index = glGetProgramResourceIndex(p.id(), interface, name);
        const GLenum prop = GL_BUFFER_BINDING;
        GLint b = -1;
        glGetProgramResourceiv(p.id(), interface, index, 1, &prop, 1, nullptr, &b);
        return b;
    };
    EXPECT_EQ(blockBinding(GL_UNIFORM_BLOCK, "FrameBlock"), binding::kFrameBlock);
    EXPECT_EQ(blockBinding(GL_UNIFORM_BLOCK, "VolumeBlock"), binding::kVolumeBlock);
    EXPECT_EQ(blockBinding(GL_UNIFORM_BLOCK, "LightingBlock"), binding::kLightingBlock);
    EXPECT_EQ(blockBinding(GL_UNIFORM_BLOCK, "ClassificationBlock"), binding::kClassificationBlock);
    EXPECT_EQ(blockBinding(GL_SHADER_STORAGE_BLOCK, "RayStatsBlock"), binding::kRayStatsBlock);

    auto samplerUnit = [&](const GlProgram& program, const char* name) {
        const GLint location = glGetUniformLocation(program.id(), name);
        GLint unit = -1;
        if (location >= 0) glGetUniformiv(program.id(), location, &unit);
        return unit;
    };
    EXPECT_EQ(samplerUnit(p, "uVolumeScalar"), binding::kVolumeScalar);
    EXPECT_EQ(samplerUnit(p, "uOpticsTable"), binding::kOpticsTable);
    EXPECT_EQ(samplerUnit(p, "uBlockVisible"), binding::kBlockVisible);
    const GlProgram& visibility = programs.get("block_visibility");
    EXPECT_EQ(samplerUnit(visibility, "uVisibleCount"), binding::kVisibleCount);
    const GlProgram& colorProgram = programs.get("raycast_unlit");
    EXPECT_EQ(samplerUnit(colorProgram, "uVolumeColor"), binding::kVolumeColor);

    // The templates program: its uniform block, storage blocks and tables.
    const GlProgram& t = programs.get("raycast_templates");
    EXPECT_EQ(t.blockSize(GL_UNIFORM_BLOCK, "TemplateBlock"), int(sizeof(TemplateBlock)));
    const GLenum prop = GL_BUFFER_BINDING;
    GLint b = -1;
    const GLuint index = glGetProgramResourceIndex(t.id(), GL_UNIFORM_BLOCK, "TemplateBlock");
    glGetProgramResourceiv(t.id(), GL_UNIFORM_BLOCK, index, 1, &prop, 1, nullptr, &b);
    EXPECT_EQ(b, binding::kTemplateBlock);
    const struct {
        const char* name;
        int binding;
    } storage[] = {{"TemplateMaterialsBlock", binding::kTemplateMaterialsBlock},
                   {"TemplatesBlock", binding::kTemplatesBlock},
                   {"PackedPhotonsBlock", binding::kPackedPhotonsBlock},
                   {"FloatPhotonsBlock", binding::kFloatPhotonsBlock}};
    for (const auto& s : storage) {
        const GLuint i = glGetProgramResourceIndex(t.id(), GL_SHADER_STORAGE_BLOCK, s.name);
        ASSERT_NE(i, GL_INVALID_INDEX) << s.name;
        glGetProgramResourceiv(t.id(), GL_SHADER_STORAGE_BLOCK, i, 1, &prop, 1, nullptr, &b);
        EXPECT_EQ(b, s.binding) << s.name;
    }
    // std430 arrays of structs: the element strides equal the C++ entries'.
    auto stride = [&](const char* member) {
        const GLuint i = glGetProgramResourceIndex(t.id(), GL_BUFFER_VARIABLE, member);
        const GLenum strideProp = GL_TOP_LEVEL_ARRAY_STRIDE;
        GLint value = -1;
        if (i != GL_INVALID_INDEX) {
            glGetProgramResourceiv(t.id(), GL_BUFFER_VARIABLE, i, 1, &strideProp, 1, nullptr,
                                   &value);
        }
        return value;
    };
    EXPECT_EQ(stride("uMaterials[0].scaleMm"), int(sizeof(GpuMaterialEntry)));
    EXPECT_EQ(stride("uTemplates[0].photonCount"), int(sizeof(GpuTemplateEntry)));
    EXPECT_EQ(samplerUnit(t, "uMaterialTable"), binding::kMaterialTable);

    // The templates-cached program: one light-volume sampler per light from kLightVolume on,
    // and the downsample uniform where GpuLightVolume sets it.
    const GlProgram& cached = programs.get("raycast_templates_cached");
    EXPECT_EQ(samplerUnit(cached, "uLightVolume[0]"), binding::kLightVolume);
    const std::string last = "uLightVolume[" + std::to_string(kMaxLights - 1) + "]";
    EXPECT_EQ(samplerUnit(cached, last.c_str()), binding::kLightVolume + kMaxLights - 1);
    EXPECT_EQ(glGetUniformLocation(cached.id(), "uLightVolumeDownsample"),
              binding::kLightVolumeDownsampleLocation);
}

}  // namespace
}  // namespace diaphane
