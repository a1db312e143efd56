// Corner annotations side by side at the top of a view (render/mpr_scene, ui/views/dvr_view): whether
// the two blocks would run into each other, so that a narrow view draws fewer lines.
#pragma once
#include <algorithm>
#include <string>

namespace render {

inline size_t longestLine(const std::string& text) {
  size_t longest = 0, start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    longest = std::max(longest, end - start);
    start = end + 1;
  }
  return longest;
}

inline std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// Blocks whose longest lines have these many characters, at fontPx, in a view widthPx wide
// (device pixels); about 0.6 em a character of the sans font, three characters apart.
inline bool cornerTextsCollide(size_t leftChars, size_t rightChars, double fontPx, double widthPx) {
  return widthPx > 0 && double(leftChars + rightChars + 3) * 0.6 * fontPx > 0.98 * widthPx;
}

}  // namespace render
