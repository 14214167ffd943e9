#include "database/entry_thumbnails.h"

#include "model/kinematics/kinematics.h"
#include "scene/offscreen_renderer.h"
#include "scene/scene_view.h"

#include <cstring>
#include <thread>

namespace gw::app {

namespace {

Eigen::VectorXd graspConfiguration(const model::KinematicModel &m, const model::Grasp &g)
{
    Eigen::VectorXd q = m.neutralConfiguration();
    for (const model::Joint &j : m.joints())
        if (auto it = g.joints.find(j.name); it != g.joints.end() && j.qSize == 1)
            q[j.qIndex] = it->second;
    return model::clampToLimits(m, q);
}

QImage toQImage(const scene::Image &image)
{
    QImage out(image.width, image.height, QImage::Format_RGBA8888);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(out.scanLine(y), image.pixel(0, y), std::size_t(image.width) * 4);
    return out;
}

} // namespace

std::vector<QImage> renderThumbnails(const std::vector<ThumbnailScene> &scenes, QSize size, std::string *error)
{
    std::vector<QImage> images(scenes.size());
    std::string problem;
    std::thread worker([&] {
        auto renderer = scene::OffscreenRenderer::create(&problem);
        if (!renderer || !renderer->makeCurrent()) {
            if (problem.empty())
                problem = "no headless OpenGL context";
            return;
        }
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            const ThumbnailScene &s = scenes[i];
            if (!s.object)
                continue;
            scene::SceneView view;
            view.resize(size.width(), size.height());
            view.setGridVisible(false);
            model::KinematicState objectState(*s.object->model);
            model::forwardKinematics(*s.object->model, objectState, s.object->model->neutralConfiguration());
            view.addBody(s.object->model, objectState, scene::SceneView::Role::Object);
            if (s.hand && s.grasp) {
                const model::KinematicModel &m = *s.hand->model;
                model::KinematicState handState(m);
                handState.base = s.grasp->wrist;
                model::forwardKinematics(m, handState, graspConfiguration(m, *s.grasp));
                view.addBody(s.hand->model, handState, scene::SceneView::Role::Hand);
            }
            view.viewAll(scene::SceneView::NamedView::Iso);
            const scene::Image image = renderer->render(view, &problem);
            if (!image.isNull())
                images[i] = toQImage(image);
        }
    });
    worker.join();
    if (error)
        *error = problem;
    return images;
}

} // namespace gw::app
