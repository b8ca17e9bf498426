// renderer/cli/warnings.cpp — warnings in full, or MD3 reader notes summarised once per model file.
#include "renderer/cli/warnings.h"

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace md3r::cli {

namespace {

bool is_md3_note(const Diagnostic& d) {
    const std::string& f = d.where.file;
    return d.where.offset >= 0 && f.size() > 4 && f.compare(f.size() - 4, 4, ".md3") == 0;
}

}  // namespace

void print_warnings(const Diagnostics& diags, std::ostream& os, bool verbose) {
    std::vector<std::string> order;                              // model files in first-seen order
    std::map<std::string, std::vector<const Diagnostic*>> notes;  // per model file
    for (const auto& d : diags.items()) {
        if (d.severity != Severity::Warning) continue;
        if (verbose || !is_md3_note(d)) {
            os << d.str() << "\n";
            continue;
        }
        auto& list = notes[d.where.file];
        if (list.empty()) order.push_back(d.where.file);
        list.push_back(&d);
    }
    for (const auto& file : order) {
        const auto& list = notes[file];
        if (list.size() == 1) {
            os << list.front()->str() << "\n";
            continue;
        }
        os << "warning: " << file << ": " << list.size() << " notes on the model data (first: " << list.front()->message
           << "); --verbose lists them\n";
    }
}

}  // namespace md3r::cli
