// Reads and checks a case directory's case.toml (schema: docs/CASE_FORMAT.md). Unknown keys,
// missing keys, wrong types and out-of-range values are InputErrors naming the file, the line, the
// key, and what is allowed.
#pragma once

#include <filesystem>
#include <string>

#include "core/CaseSpec.hpp"
#include "io/GeneratorParameters.hpp"  // describe_generators()

namespace flexwave {

// The schema (keys, defaults, ranges) is io/CaseSchema.hpp; CaseSpec::effective_settings gets
// the case as TOML with every default filled in (what case_used.toml holds).
//
// path: a case directory (containing case.toml) or a .toml file. Relative mesh paths in the file
// are resolved against the file's directory.
CaseSpec read_case(const std::filesystem::path& path);

// Same, from TOML text; source_name is used in messages and relative paths resolve against
// base_dir.
CaseSpec parse_case(const std::string& text, const std::filesystem::path& source_name,
                    const std::filesystem::path& base_dir);

}  // namespace flexwave
