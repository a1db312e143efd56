#include "ui/pacs/pacs_worker.h"

#include <QMetaType>
#include <exception>
#include <memory>
#include <utility>

#include "pacs/client.h"
#include "pacs/retrieve_folder.h"
#include "ui/pacs/pacs_cache.h"

Q_DECLARE_METATYPE(std::vector<pacs::StudyRecord>)
Q_DECLARE_METATYPE(std::vector<pacs::SeriesRecord>)

namespace ui {

namespace {

struct Cancelled {
  int received;
};

}  // namespace

PacsWorker::PacsWorker(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::vector<pacs::StudyRecord>>();
  qRegisterMetaType<std::vector<pacs::SeriesRecord>>();
}

PacsWorker::~PacsWorker() { runner_.stop(); }

pacs::ClientOptions PacsWorker::options() const {
  pacs::ClientOptions o;
  o.timeoutS = timeoutS_;
  o.deadlineS = deadlineS_;
  o.minRateKBps = minRateKBps_;
  return o;
}

bool PacsWorker::start(JobRunner::Job job) {
  return runner_.start(std::move(job), [this](std::exception_ptr error) -> JobRunner::Deliver {
    try {
      std::rethrow_exception(error);
    } catch (const Cancelled& c) {
      return [this, n = c.received] { emit cancelled(n); };
    } catch (const std::exception& e) {
      return [this, message = QString::fromStdString(e.what())] { emit failed(message); };
    }
  });
}

bool PacsWorker::findStudies(const pacs::Server& server, const QString& password, const pacs::StudyQuery& query) {
  return start([this, server, password, query, options = options()]() -> JobRunner::Deliver {
    pacs::checkStudyQuery(query);
    auto client = pacs::makeClient(server, password.toStdString(), options);
    auto studies = client->findStudies(query);
    return [this, studies] { emit studiesFound(studies); };
  });
}

bool PacsWorker::findSeries(const pacs::Server& server, const QString& password, const QString& studyUid) {
  return start([this, server, password, studyUid, options = options()]() -> JobRunner::Deliver {
    auto client = pacs::makeClient(server, password.toStdString(), options);
    auto series = client->findSeries(studyUid.toStdString());
    return [this, studyUid, series] { emit seriesFound(studyUid, series); };
  });
}

bool PacsWorker::retrieve(const pacs::Server& server, const QString& password, const QString& cacheRoot,
                          const std::vector<Item>& items) {
  return start([this, server, password, cacheRoot, items, options = options()]() -> JobRunner::Deliver {
    const PacsCache cache(cacheRoot);
    auto client = pacs::makeClient(server, password.toStdString(), options);
    // How many images each series has, asked first so progress and completeness have a total.
    std::vector<int> expected;
    int total = 0;
    for (const Item& item : items) {
      const auto found = client->findSeries(item.studyUid.toStdString(), item.seriesUid.toStdString());
      if (found.empty())
        throw std::runtime_error("the server has no series " + item.seriesUid.toStdString());
      expected.push_back(found.front().images);
      total = total < 0 || found.front().images < 0 ? -1 : total + found.front().images;
    }
    emit progress(0, total);
    int received = 0, written = 0, images = 0;
    for (size_t i = 0; i < items.size(); ++i) {
      const Item& item = items[i];
      cache.clearComplete(item.studyUid, item.seriesUid);
      pacs::RetrieveFolder folder(cache.seriesFolder(item.studyUid, item.seriesUid).toStdString());
      const int before = received;
      const pacs::RetrieveOutcome outcome = client->retrieve(
          item.studyUid.toStdString(), item.seriesUid.toStdString(), folder, [&](int n) {
            emit progress(before + n, total);
            return !runner_.cancelRequested();
          });
      received += outcome.received;
      written += outcome.written;
      if (outcome.cancelled || runner_.cancelRequested()) throw Cancelled{received};
      if (expected[i] >= 0 && folder.count() < expected[i]) {
        throw std::runtime_error("only " + std::to_string(folder.count()) + " of the series' " +
                                 std::to_string(expected[i]) + " images arrived");
      }
      cache.markComplete(item.studyUid, item.seriesUid, folder.count());
      images += folder.count();
    }
    return [this, images, written] { emit retrieved(images, written); };
  });
}

bool PacsWorker::store(const pacs::Server& server, const QString& password, const QStringList& files) {
  std::vector<std::string> paths;
  for (const QString& f : files) paths.push_back(f.toStdString());
  return start([this, server, password, paths, options = options()]() -> JobRunner::Deliver {
    auto client = pacs::makeClient(server, password.toStdString(), options);
    const int accepted = client->store(paths);
    return [this, accepted] { emit stored(accepted); };
  });
}

}  // namespace ui
