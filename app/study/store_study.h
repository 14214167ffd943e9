#pragma once

#include "model/grasp/grasp.h"

#include <QString>

#include <vector>

namespace gw::sim {
struct StudyResult;
}

namespace gw::app {

class Document;

/// Keeps studies with the document grasp's validation (Document::storeStudies, one undo step "Store
/// the Study"): the database gets them with the grasp. A refinement without a validation takes the
/// nominal trial of `first` (the first study's result) as its validation. False with `error` set when
/// the grasp has no current refinement or nothing to validate it by.
bool storeStudies(
    Document &document, const std::vector<model::StudyRecord> &studies, const sim::StudyResult &first, QString *error);

} // namespace gw::app
