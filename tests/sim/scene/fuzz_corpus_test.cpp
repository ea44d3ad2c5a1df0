// The scene loader on hostile input: every file of tests/fuzz_corpus/ (hand-written cases and
// the coverage-minimal corpus of bench/fuzz/run.sh, same format as the fuzz target: the scene
// text, then NUL-separated --set overrides) loads or is refused with an InputError that names
// the file (or the --set flag at fault). A scene that loads reads back from its resolved JSON (the
// checkpoint's copy) to the same resolved JSON. Under the sanitizer build this is the fuzzer's
// regression suite.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scene/scene_loader.hpp"
#include "sim/scene/scene_size.hpp"

namespace isph::fuzz_corpus_test {
namespace {

TEST(FuzzCorpus, EveryInputLoadsOrIsRefusedWithInputError) {
    const std::filesystem::path dir =
        std::filesystem::path(ISPH_SOURCE_DIR) / "tests" / "fuzz_corpus";
    int inputs = 0, loaded = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        std::ifstream in(e.path(), std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        const std::string bytes = s.str();
        const std::size_t nul = bytes.find('\0');
        std::vector<std::string> overrides;
        for (std::size_t at = nul; at != std::string::npos && at < bytes.size();) {
            const std::size_t next = bytes.find('\0', at + 1);
            overrides.push_back(
                bytes.substr(at + 1, next == std::string::npos ? next : next - at - 1));
            at = next;
        }
        ++inputs;
        try {
            const SceneSpec spec = parse_scene_text(bytes.substr(0, nul), "fuzz.json", overrides);
            EXPECT_EQ(parse_scene_text(spec.resolved_json, "fuzz.json").resolved_json,
                      spec.resolved_json)
                << e.path();
            EXPECT_FALSE(std::isnan(estimate_size(spec).particles())) << e.path();
            ++loaded;
        } catch (const InputError& err) {
            // it names where the fault is: the file, or the --set flag
            const std::string m = err.what();
            EXPECT_TRUE(m.rfind("fuzz.json: ", 0) == 0 || m.rfind("--set: ", 0) == 0) << m;
        } catch (const std::exception& err) {
            ADD_FAILURE() << e.path() << ": not an InputError: " << err.what();
        }
    }
    EXPECT_GE(inputs, 20);
    EXPECT_LT(loaded, inputs);  // most hostile inputs are refused
}

// found by the sanitizer run of the corpus: 20000 nested arrays overflowed the stack in the
// (recursive) printing of the error message; now the depth is refused while parsing
TEST(FuzzCorpus, DeepNestingIsRefusedWithItsLimit) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    for (const auto& [text, overrides] :
         std::vector<std::pair<std::string, std::vector<std::string>>>{
             {deep, {}}, {"{\"a\": " + deep + "}", {}}, {"{}", {"render.width=" + deep}}}) {
        try {
            parse_scene_text(text, "deep.json", overrides);
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("nested at most 32 levels deep"),
                      std::string::npos)
                << std::string(e.what()).substr(0, 200);
        }
    }
}

}  // namespace
}  // namespace isph::fuzz_corpus_test
