// diaphane-cli: headless rendering, inspection and benchmarks.

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "Args.h"
#include "Commands.h"
#include "core/Error.h"
#include "core/Methods.h"

namespace {

// One section per command: `diaphane-cli --help` prints them all, `diaphane-cli CMD --help`
// its own. "%s" in a section stands for the list of methods (from the table of methods).
struct Usage {
    const char* command;
    const char* text;
};

constexpr Usage kUsage[] = {
    {"render",
     "  render  --phantom NAME [--color] --size WxH --out FILE.png\n"
     "          --method %s\n"
     "          [--threads N] [--azimuth DEG] [--elevation DEG]\n"
     "          [--step F] [--resolution N] [--no-jitter]\n"
     "          [--exposure E]  fixes the exposure (else automatic, from the frame)\n"
     "          [--tone-curve aces|reinhard|clip]  default aces (a filmic shoulder)\n"
     "          [--gpu]  on the GPU (OpenGL 4.5, headless EGL), else the CPU\n"
     "          [--light-dir X,Y,Z] [--ambient A]\n"
     "          templates: [--thin-part K] [--early-photon T] [--templates-per-sample N]\n"
     "          [--template-count N] [--initial-lights N] [--threshold T] [--packed]\n"
     "          [--no-boundaries]\n"
     "          templates-cached: [--light-volume-resolution full|half|quarter]\n"
     "          [--no-global-shadow]\n"
     "          pathtrace: [--spp N] [--seed S] [--max-depth D]\n"
     "  render  PATH --out FILE.png [--series UID] [--spacing X,Y,Z] [--labels FILE]\n"
     "          [--label-table FILE] [--preset NAME] [--mask-background] (see README)\n"
     "  render  STORE.h5 --out FILE.png --budget-mib N [--stream-frames N] [--save-frames]\n"
     "          [--frame-interval-ms MS]  streams a store larger than N MiB (unlit, phong)\n"
     "  render  --project FILE.diaphane --out FILE.png [--size WxH] [--threads N]\n"
     "          [--exposure E] [--tone-curve NAME]  override the project's\n"},
    {"movie",
     "  movie   --project FILE.diaphane --turntable --out FILE.mp4|FOLDER\n"
     "          [--frames N | --duration SEC] [--size WxH] [--fps F] [--crf Q]\n"
     "          [--azimuth-sweep DEG] [--elevation-swing DEG] [--threads N]\n"
     "          [--exposure E] [--tone-curve NAME]\n"},
    {"info", "  info    --phantom NAME [--color] [--json] | info PATH [--json] [--series UID]\n"},
    {"convert",
     "  convert PATH --out FILE.h5 [--brick N] [--levels N] [--memory-budget MIB]\n"
     "          [--threads N] [--deflate 1..9] [--json] [--quiet] and PATH's options\n"
     "          (--series, --spacing, --orientation, --segmentation, --label-table, ...)\n"
     "          writes a bricked multi-resolution store (BigDataViewer HDF5 + XML, XDMF)\n"},
    {"templates",
     "  templates [--opacity A] [--albedo R] [--lights N] [--threshold T] [--seed S]\n"
     "          [--refractive-index N] [--merge-grid G] [--json]\n"},
    {"bench",
     "  bench   [--quick|--full|--real] --out DIR [--cache DIR] [--threads N] [--data DIR]\n"
     "          [--no-vtk] [--no-gpu] [--no-data]  (VTK rows need X: xvfb-run -a)\n"
     "          [--scenes head,head-colour,hand-colour,lidc-ct] [--no-scaling]\n"
     "          [--size N] [--resolution N] [--max-spp N] [--frames N]\n"
     "          --real: the real-size scenes (../shared/data), every cost a user feels:\n"
     "          load (and DCMTK's decode), first frame, camera move, light change and\n"
     "          material edit to full quality, peak RSS, derived bytes; VTK's mappers\n"
     "          [--scenes lidc-chest,totalseg-ct,cthead,vh-colour (and ID@512 resampled)]\n"
     "          [--sizes 512,1024] [--methods unlit,phong,...] [--resample N (0: none)]\n"
     "          [--reference-size N]  the path-traced reference's size (default 128)\n"},
    {"pacs",
     "  pacs    echo --server AET@HOST:PORT [--aet OURS] [--timeout S]\n"
     "  pacs    find --server AET@HOST:PORT --level patient|study|series|image [--json]\n"
     "          [--patient-name P] [--patient-id I] [--accession A] [--modality M]\n"
     "          [--study-date FROM-TO] [--study UID] [--series UID] [--max N]\n"
     "  pacs    get --server AET@HOST:PORT --series UID --out DIR [--study UID]\n"
     "          [--move-to-port N]  C-MOVE to our storage SCP on port N, else C-GET\n"
     "          every pacs command: [--aet OURS] [--timeout S] [--tls] [--tls-ca FILE]\n"
     "          [--tls-cert FILE --tls-key FILE] [--tls-no-verify]\n"},
};

void printSection(FILE* to, const Usage& u) {
    const std::string methods = diaphane::methodNameList("|");
    std::string text = u.text;
    for (std::size_t at; (at = text.find("%s")) != std::string::npos;) {
        text.replace(at, 2, methods);
    }
    std::fputs(text.c_str(), to);
}

void printUsage(FILE* to) {
    std::fputs(
        "usage: diaphane-cli COMMAND [OPTIONS]   (diaphane-cli COMMAND --help: one command)\n"
        "  --version                 print the version\n",
        to);
    for (const Usage& u : kUsage) printSection(to, u);
}

/// `diaphane-cli CMD --help`: CMD's section, or false when CMD has none.
bool printCommandHelp(const std::string& command) {
    bool any = false;
    for (const Usage& u : kUsage) {
        if (command == u.command) {
            if (!any) std::printf("usage: diaphane-cli %s [OPTIONS]\n", u.command);
            printSection(stdout, u);
            any = true;
        }
    }
    return any;
}

bool asksForHelp(const diaphane::cli::ArgList& args) {
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") return true;
    }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace diaphane::cli;
    if (argc < 2) {
        printUsage(stderr);
        return 2;
    }
    const std::string command = argv[1];
    const ArgList args(argv + 2, argv + argc);
    try {
        if (command == "--version" || command == "version") {
            std::printf("diaphane-cli %s\n", DIAPHANE_VERSION);
            return 0;
        }
        if (command == "--help" || command == "help" || command == "-h") {
            printUsage(stdout);
            return 0;
        }
        if (asksForHelp(args) && printCommandHelp(command)) return 0;
        if (command == "render") return runRender(args);
        if (command == "info") return runInfo(args);
        if (command == "templates") return runTemplates(args);
        if (command == "bench") return runBench(args);
        if (command == "movie") return runMovie(args);
        if (command == "pacs") return runPacs(args);
        if (command == "convert") return runConvert(args);
        throw UsageError("unknown command '" + command + "' (try --help)");
    } catch (const UsageError& e) {
        std::fprintf(stderr, "diaphane-cli: error: %s\n", e.what());
        return 2;
    } catch (const diaphane::Error& e) {
        std::fprintf(stderr, "diaphane-cli: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "diaphane-cli: internal error: %s\n", e.what());
        return 3;
    }
}
