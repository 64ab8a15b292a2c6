// The journal of a resumable tabulation (docs/acv_kernel_table.md, "Resuming"): a header naming
// the configuration, then one record per completed slice, each with its own CRC-32, appended and
// flushed as slices finish, so an interrupted run leaves every finished slice readable.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "seakeep/acv_kernel/kernel_table.hpp"
#include "seakeep/core/error.hpp"

namespace seakeep::acv_kernel {
namespace {

constexpr char kJournalMagic[8] = {'S', 'K', 'A', 'C', 'V', 'K', 'J', '\0'};
constexpr std::uint32_t kJournalVersion = 1;

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

template <class T>
bool get(const std::string& in, std::size_t& pos, T& v) {
  if (pos + sizeof(T) > in.size()) return false;
  std::memcpy(&v, in.data() + pos, sizeof(T));
  pos += sizeof(T);
  return true;
}

// Everything that determines the values (not threads, not storage).
std::string fingerprint(const TableSpec& s) {
  std::string f;
  put<double>(f, s.params.depth);
  put<double>(f, s.params.alpha);
  put<double>(f, s.params.beta);
  put<double>(f, s.tol);
  put<std::uint32_t>(f, static_cast<std::uint32_t>(s.method));
  put<std::uint32_t>(f, s.trim ? 1u : 0u);
  for (const auto* g : {&s.times, &s.rx, &s.ry}) {
    put<std::uint64_t>(f, g->size());
    for (double v : *g) put<double>(f, v);
  }
  return f;
}

std::string header(const TableSpec& s) {
  std::string h(kJournalMagic, 8);
  put<std::uint32_t>(h, kJournalVersion);
  const std::string f = fingerprint(s);
  put<std::uint64_t>(h, f.size());
  h += f;
  put<std::uint32_t>(h, crc32(reinterpret_cast<const unsigned char*>(h.data()), h.size()));
  return h;
}

void write_new(const std::string& path, const std::string& head) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  out.flush();
  if (!out) throw core::InputError(path, "", "cannot write the tabulation journal");
}

}  // namespace

std::vector<Slice> open_journal(const TableSpec& spec, const std::string& path) {
  const std::string head = header(spec);
  std::vector<Slice> slices;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    write_new(path, head);
    return slices;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (bytes.size() < head.size() && head.compare(0, bytes.size(), bytes) == 0) {  // torn header
    write_new(path, head);
    return slices;
  }
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kJournalMagic, 8) != 0)
    throw core::InputError(path, "magic", "not a seakeep tabulation journal (delete it or choose another output)");
  if (bytes.compare(0, head.size(), head) != 0)
    throw core::InputError(path, "configuration",
                           "the partial table was written for another configuration: delete it to start again");
  std::size_t pos = head.size(), good = pos;
  while (pos < bytes.size()) {
    const std::size_t start = pos;
    Slice s;
    std::uint64_t index = 0, count = 0;
    if (!get(bytes, pos, index) || !get(bytes, pos, s.error) || !get(bytes, pos, count)) break;
    if (index >= spec.times.size() || count > spec.rx.size() * spec.ry.size() || pos + count * 8 + 4 > bytes.size()) break;
    s.index = static_cast<std::size_t>(index);
    s.values.resize(static_cast<std::size_t>(count));
    if (count > 0) std::memcpy(s.values.data(), bytes.data() + pos, count * 8);  // data() may be null when empty
    pos += count * 8;
    std::uint32_t crc = 0;
    get(bytes, pos, crc);
    if (crc != crc32(reinterpret_cast<const unsigned char*>(bytes.data() + start), pos - 4 - start)) break;
    slices.push_back(std::move(s));
    good = pos;
  }
  if (good < bytes.size()) std::filesystem::resize_file(path, good);  // drop a torn or damaged tail
  return slices;
}

void append_journal(const std::string& path, std::size_t index, const std::vector<double>& values, double error) {
  std::string r;
  put<std::uint64_t>(r, index);
  put<double>(r, error);
  put<std::uint64_t>(r, values.size());
  r.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  put<std::uint32_t>(r, crc32(reinterpret_cast<const unsigned char*>(r.data()), r.size()));
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out.write(r.data(), static_cast<std::streamsize>(r.size()));
  out.flush();
  if (!out) throw core::InputError(path, "", "cannot append to the tabulation journal");
}

}  // namespace seakeep::acv_kernel
