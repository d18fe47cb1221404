// POST /v1/sessions/import bodies (a session export as JSON lines), applied to a real
// session store on a scratch journal; an imported session is deleted again.

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "fuzz_input.hpp"
#include "sceam/server/metrics.hpp"
#include "sceam/server/session_journal.hpp"
#include "sceam/server/session_store.hpp"
#include "sceam/server/session_transfer.hpp"

namespace {

struct Store {
  Store() {
    std::string dir =
        (std::filesystem::temp_directory_path() / "sceam-fuzz-import-XXXXXX").string();
    if (::mkdtemp(dir.data()) == nullptr) std::abort();
    journal = std::make_unique<sceam::server::SessionJournal>(
        std::filesystem::path(dir) / "sceam.db", sceam::server::SessionJournal::Sync::kNormal);
    sessions = std::make_unique<sceam::server::SessionStore>(*journal, metrics, 4);
  }
  sceam::server::Metrics metrics;
  std::unique_ptr<sceam::server::SessionJournal> journal;
  std::unique_ptr<sceam::server::SessionStore> sessions;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Store store;
  sceam::fuzz::Refusable([&] {
    const auto session =
        sceam::server::ImportSession(*store.sessions, sceam::fuzz::Text(data, size), 1'000'000);
    store.sessions->Delete(session->info().id);
  });
  return 0;
}
