#pragma once
// The structure check a Level-5 MAT file passes before matio reads any of it. matio trusts the
// sizes in a file: it allocates whatever a data element's tag declares (a corrupt 1 KB file made it
// ask for 8 x 1.6 GB), reads a cut-short compressed variable without complaint and ignores a failed
// zlib check, returning corrupt values. So every top-level element is walked here first, as the
// format defines it (MathWorks, "MAT-File Format", Level 5: data element tags, miMATRIX
// sub-elements, cell and structure contents): each tag must fit inside its parent, a numeric or
// char array's data must hold exactly its dimensions' element count, every compressed variable must
// inflate to exactly its declared size with a valid Adler-32, and only the classes matio reads
// safely are accepted (numeric, logical, char, sparse, cell, struct, object). The walk costs one
// pass over the (inflated) bytes, bounded by the file: deflate expands at most 1032:1.
#include <filesystem>

namespace hf::datasets {

// Throws hf::core::Error naming the file, the element and (once its header is read) the variable.
void check_mat_file_structure(const std::filesystem::path& path);

}  // namespace hf::datasets
