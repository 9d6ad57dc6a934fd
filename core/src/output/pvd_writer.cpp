// ParaView collection writer.
#include "wcmps/output/pvd_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/xml_escape.hpp"

namespace wcmps::output {

PvdCollection::PvdCollection(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}

void PvdCollection::add(Real time, const std::string& relative_file) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument(
        fmt::format("collection '{}': time of '{}' is not finite", path_.string(), relative_file));
  }
  entries_.push_back(PvdEntry{time, relative_file});
  try {
    write();
  } catch (...) {
    entries_.pop_back();  // the file on disk still holds the previous list: keep both in step
    throw;
  }
}

void PvdCollection::write() const {
  std::string text;
  text += "<?xml version=\"1.0\"?>\n";
  text += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  text += "  <Collection>\n";
  for (const PvdEntry& entry : entries_) {
    // fmt's "{}" for a double is the shortest text that reads back to the same value.
    text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", entry.time,
                        xml_escape(entry.file));
  }
  text += "  </Collection>\n";
  text += "</VTKFile>\n";
  write_file_atomically(path_, text);
}

void PvdCollection::restore(std::vector<PvdEntry> entries) {
  entries_ = std::move(entries);
  write();
}

}  // namespace wcmps::output
