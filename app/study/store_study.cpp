#include "study/store_study.h"

#include "editing/document.h"

#include "sim/study/study.h"

namespace gw::app {

bool storeStudies(
    Document &document, const std::vector<model::StudyRecord> &studies, const sim::StudyResult &first, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!document.refinementIsCurrent())
        return fail(Document::tr("refine the grasp first: a study is kept with the grasp's validation"));
    if (studies.empty())
        return fail(Document::tr("there is no study to store"));
    model::Grasp nominal; // the study's nominal trial, for a grasp refined without a validation
    sim::storeStudy(nominal, studies.front(), first, sim::RefinementOptions{}.validation);
    if (!document.refinement().validation && !nominal.validation)
        return fail(Document::tr("the grasp has no validation and the study no nominal trial to give it one"));
    return document.storeStudies(studies, nominal.validation.value_or(model::ValidationRecord{}));
}

} // namespace gw::app
