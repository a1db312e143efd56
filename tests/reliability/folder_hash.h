// A fingerprint of everything under a folder, to prove a command left its input untouched.
#pragma once
#include <map>
#include <string>

namespace reliability {

// Relative path -> digest of what is there: file contents and mode, a link's target (links
// are not followed, so a symlink loop is fine), or a folder marker.
using FolderFingerprint = std::map<std::string, std::string>;

FolderFingerprint fingerprint(const std::string& root);

// Human-readable differences ("changed a.dcm", "added x", "removed y"), empty if equal.
std::string differences(const FolderFingerprint& before, const FolderFingerprint& after);

}  // namespace reliability
