// Which client API a GLSL source was written for, as its own text says: the
// words only Vulkan GLSL has, and the ones Vulkan GLSL refuses. Read by one
// scan of the source's words: the std::regex searches these replace cost a
// quarter of a cold run's CPU (libstdc++ tries its whole alternation at every
// character), four times per input.
#pragma once

#include <string_view>

namespace tierlint {

// True when the source uses something only Vulkan GLSL has: descriptor sets
// (`set =`), push constants, subpass inputs, gl_VertexIndex /
// gl_InstanceIndex, specialization constants, or a Vulkan-only extension.
bool LooksLikeVulkanGlsl(std::string_view source);

// True when nothing in an OpenGL GLSL source is what Vulkan GLSL refuses: a
// non-opaque uniform outside a block, gl_VertexID / gl_InstanceID, atomic
// counters, subroutines. Such a source compiles to the same code for either
// client, and is compiled for Vulkan: glslang builds its built-in symbol
// tables once per (version, client) in a process, at 60-150 ms each, so one
// client for the shaders that allow it halves that cost on a mixed tree. A
// source this misjudges fails for Vulkan and is compiled for OpenGL after.
bool PortableToVulkan(std::string_view source);

}  // namespace tierlint
