#pragma once
// Shader programs for the 2D and 3D renderers: compile and link, with the GL's log in the error.
// Needs a current GL context (OsmesaContext).
#include <initializer_list>
#include <utility>

namespace isph::render {

/// A linked program from the vertex and fragment shaders' source parts (concatenated in order),
/// with the given attribute locations bound before linking. Throws std::runtime_error with the
/// compile or link log, naming `what`.
unsigned int link_program(std::initializer_list<const char*> vertex_parts,
                          std::initializer_list<const char*> fragment_parts,
                          std::initializer_list<std::pair<unsigned int, const char*>> attributes,
                          const char* what);

}  // namespace isph::render
