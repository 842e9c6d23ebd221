// The sections of the report (report.h), one factory each; reportSections() lists them in results.md order.
// A new study is one more factory here and one more entry there.
#pragma once

#include <string>
#include <vector>

#include "app/report/report.h"

namespace mm::app {

ReportSection setsSection();            // the data sets and their settings (report_tables.cpp)
ReportSection comSection();             // Figure 1: CoM acceleration and flight phases (report_clips.cpp)
ReportSection dtwSection();             // Figure 2: DTW cost matrices with and without the feet (report_clips.cpp)
ReportSection tablesSection();          // Tables 1-3, Figures 3-6, model against PCA (report_tables.cpp)
ReportSection blendsSection();          // Figures 7-9: rendered blends, and the synthesis check (report_blends.cpp)
ReportSection reconstructionSection();  // full-rank reconstruction of every set (report_tables.cpp)
ReportSection sparseSection();          // hidden cells completed (core/studies/holdout_study.h) (report_studies.cpp)
ReportSection decompositionSection();   // HOSVD, ST-HOSVD, HOOI; Euler and quaternion (report_studies.cpp)
ReportSection alignmentSection();       // key events spread over the aligned cells (report_alignment.cpp)

// Manifests of the data sets the report uses, relative to the checkout: the shipped sets, or (quick) the tiny
// test set.
std::vector<std::string> reportDataSets(bool quick);
// Those and the other shipped sets (sparse, walks in quaternions): the alignment section covers every one.
std::vector<std::string> alignmentDataSets(bool quick);
// The set's name from its manifest path ("assets/datasets/hdm05-reach.toml" -> "hdm05-reach").
std::string dataSetName(const std::string& manifest);

}  // namespace mm::app
