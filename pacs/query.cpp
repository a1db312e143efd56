#include "pacs/query.h"

#include <cctype>
#include <stdexcept>

namespace pacs {

namespace {
bool isDate(const std::string& s) {
  if (s.size() != 8) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  const int month = std::stoi(s.substr(4, 2)), day = std::stoi(s.substr(6, 2));
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}
}  // namespace

void checkStudyQuery(const StudyQuery& q) {
  if (q.date.empty()) return;
  const size_t dash = q.date.find('-');
  const bool ok = dash == std::string::npos
                      ? isDate(q.date)
                      : (dash == 0 || isDate(q.date.substr(0, dash))) &&
                            (dash + 1 == q.date.size() || isDate(q.date.substr(dash + 1))) && q.date.size() > 1;
  if (!ok) throw std::invalid_argument("date '" + q.date + "' is not YYYYMMDD or YYYYMMDD-YYYYMMDD");
}

}  // namespace pacs
