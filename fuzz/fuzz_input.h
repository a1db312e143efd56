// What the fuzz harnesses share: a private scratch folder, the series input format, and
// the load step they drive.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fuzz {

// A folder of this process's own under $TMPDIR (or /tmp), created on first use.
const std::string& scratchFolder();

void writeFile(const std::string& path, const uint8_t* data, size_t size);

// Several files in one input: each is a 4-byte little-endian length, then that many bytes.
// A length past the end takes what is left. At most maxFiles files.
std::vector<std::string> splitFiles(const uint8_t* data, size_t size, size_t maxFiles);
std::string joinFiles(const std::vector<std::string>& files);

// scanFolder(path), then loadSeries of every series whose claimed size is modest; io::Error
// is the expected outcome for most inputs. Anything else escaping (or a crash, a hang, a
// sanitizer report) is a finding.
void scanAndLoad(const std::string& path);

}  // namespace fuzz
