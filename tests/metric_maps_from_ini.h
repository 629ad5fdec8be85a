// Creating MRPT metric maps from .ini text, as MRPT's apps do (pf-localization, rawlog-edit,
// observations2map): TSetOfMetricMapInitializers, then CMultiMetricMap.
#pragma once

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/CMultiMetricMap.h>

#include <functional>
#include <string>

namespace samplemap::test {

/// The maps the [MetricMap] section of `ini` creates.
inline mrpt::maps::CMultiMetricMap maps_from_ini(const std::string& ini) {
    mrpt::config::CConfigFileMemory config(ini);
    mrpt::maps::TSetOfMetricMapInitializers initializers;
    initializers.loadFromConfigFile(config, "MetricMap");
    mrpt::maps::CMultiMetricMap maps;
    maps.setListOfMaps(initializers);
    return maps;
}

/// The message of what `f` throws, or "" when it throws nothing.
inline std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace samplemap::test
