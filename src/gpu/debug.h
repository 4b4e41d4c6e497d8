// GL error reporting: KHR_debug messages to stderr, and the renderer string.
#pragma once
#include <string>

namespace penumbra::gpu {

// Installs a KHR_debug callback printing errors (and, when verbose, all messages) to stderr.
// Enabled in debug builds and whenever PENUMBRA_GL_DEBUG=1 is set.
void enableDebugOutput(bool verbose = false);
// enableDebugOutput in debug builds (NDEBUG unset) or when PENUMBRA_GL_DEBUG is set
// (PENUMBRA_GL_DEBUG=2: every message, not only errors).
void enableDebugOutputIfRequested();
// "vendor / renderer / version" of the current context.
std::string contextDescription();
// True when the current context is Mesa's software rasterizer (llvmpipe/softpipe).
bool isSoftwareRenderer();

}  // namespace penumbra::gpu
