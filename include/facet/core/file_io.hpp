// Whole-file reads with a size cap, and atomic writes.
//
// Every image writer goes through write_file_atomic: the bytes go to a temporary file beside the
// target, which is renamed over it only once it is complete, so a failure never leaves a
// half-written output file behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace facet {

// Reads all of `path`. Throws kIo if it cannot be opened or read, kInput if it is larger than
// max_bytes.
std::vector<std::uint8_t> read_file(const std::string& path, std::size_t max_bytes = 1ULL << 32);

// Writes `bytes` to `path` through a temporary file and a rename. Throws kIo on failure, after
// removing the temporary file; an existing file at `path` is then left untouched.
void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace facet
