// The option table on arbitrary "key=value" lines, through the library and through an .ini
// section read by MRPT's generic API: both accept the same texts, or both refuse them.
#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <utility>
#include <vector>

#include "fuzz_input.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream lines(samplemap::fuzz::bytes_of(data, size));
    std::vector<std::pair<std::string, std::string>> texts;
    std::string ini = "[learning]\n";
    for (std::string line; std::getline(lines, line) && texts.size() < 32;) {
        const std::size_t equals = line.find('=');
        if (equals == std::string::npos) continue;
        const std::string key = line.substr(0, equals), value = line.substr(equals + 1);
        // Only what an .ini line carries unchanged: a lower-case key, a value without control
        // bytes, comment markers, MRPT's preprocessor syntax (@define, ${...}), backslashes
        // (line continuation), brackets, quotes or blanks at its ends.
        if (key.empty() ||
            key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos)
            continue;
        const bool control = std::any_of(value.begin(), value.end(), [](char c) {
            return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
        });
        if (control || value.find_first_of(";#/=[]\"'@$\\") != std::string::npos || value.empty() ||
            value.front() == ' ' || value.back() == ' ' || value.front() == '\t' ||
            value.back() == '\t')
            continue;
        bool repeated = false;
        for (const auto& [k, v] : texts)
            repeated = repeated || k == key;
        if (repeated) continue;
        texts.emplace_back(key, value);
        ini += key + "=" + value + "\n";
    }
    bool library_accepts = true;
    samplemap::LearningOptions options;
    try {
        samplemap::set_learning_options(options, texts);
        samplemap::validate(options);
    } catch (const samplemap::OptionError&) {
        library_accepts = false;
    }
    bool ini_accepts = true;
    samplemap::mrpt_adapter::CSampleBasedMap::TLearningOptions from_ini;
    try {
        mrpt::config::CConfigFileMemory source(ini);
        from_ini.loadFromConfigFile(source, "learning");
    } catch (const std::invalid_argument&) {
        ini_accepts = false;
    }
    if (library_accepts != ini_accepts) std::abort();
    if (library_accepts && !samplemap::same_recorded_options(options, from_ini)) std::abort();
    return 0;
}
