// The files the previewer writes: F12 screenshots, saved stills, the stats file for tests.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/image.h"

namespace penumbra::app {

// `configured` (created if missing), or the working directory when it is empty; throws
// InputError when the folder cannot be made.
std::string outputFolder(const std::string& configured);
// "<folder>/<prefix>-YYYYmmdd-HHMMSS" (local time), with "-2", "-3"... appended when a file of
// that stem with extension `ext` exists already.
std::string uniqueStem(const std::string& folder, const std::string& prefix, const std::string& ext);
// RGB times `exposure` (A and other channels unchanged).
Image exposed(Image colour, float exposure);
// Writes `j` (indented) to `path` atomically.
void writeJsonFile(const std::string& path, const nlohmann::json& j);

}  // namespace penumbra::app
