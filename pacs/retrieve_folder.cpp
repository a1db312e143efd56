#include "pacs/retrieve_folder.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/dicom_uid.h"

namespace fs = std::filesystem;

namespace pacs {

namespace {
const char kFinal[] = ".dcm";
const char kTemp[] = ".dcm.partial";

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}
}  // namespace

bool RetrieveFolder::isValidUid(const std::string& uid) { return core::isValidDicomUid(uid); }

RetrieveFolder::RetrieveFolder(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) throw std::runtime_error("cannot create folder '" + dir_ + "': " + ec.message());
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file()) continue;
    if (endsWith(name, kTemp)) {
      fs::remove(entry.path(), ec);  // a half-written image of an interrupted retrieve
    } else if (endsWith(name, kFinal)) {
      const std::string uid = name.substr(0, name.size() - (sizeof kFinal - 1));
      if (isValidUid(uid)) present_.insert(uid);
    }
  }
}

bool RetrieveFolder::add(const std::string& uid, const std::function<void(const std::string&)>& write) {
  if (!isValidUid(uid)) throw std::runtime_error("the server sent an image whose SOP Instance UID is not a valid UID");
  if (has(uid)) return false;
  const std::string temp = dir_ + "/" + uid + kTemp, final = dir_ + "/" + uid + kFinal;
  try {
    write(temp);
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  if (std::rename(temp.c_str(), final.c_str()) != 0) {
    std::remove(temp.c_str());
    throw std::runtime_error("cannot rename '" + temp + "' into place");
  }
  present_.insert(uid);
  return true;
}

}  // namespace pacs
