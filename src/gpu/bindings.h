// The engine's view of the binding points the shaders use (one table: shaders/bindings.h).
#pragma once
#include "../../shaders/bindings.h"
