#pragma once

#include <osg/Group>
#include <osg/MatrixTransform>

#include <memory>
#include <vector>

namespace gw::model {
class KinematicModel;
struct KinematicState;
} // namespace gw::model

namespace gw::scene {

/// The scene graph of one body: a transform per link holding its visual geometry.
class BodyNodes {
public:
    explicit BodyNodes(std::shared_ptr<const model::KinematicModel> model);

    osg::Group *root() const { return m_root.get(); }
    const model::KinematicModel &model() const { return *m_model; }
    /// Sets every link transform from the state (base * link pose).
    void update(const model::KinematicState &state);
    /// The world transform link `link` is drawn with; throws std::out_of_range for no such link.
    const osg::Matrixd &linkMatrix(int link) const { return m_links.at(link)->getMatrix(); }
    /// The link whose transform is `node`, -1 when it is none of this body's.
    int linkOf(const osg::Node *node) const;

private:
    std::shared_ptr<const model::KinematicModel> m_model;
    osg::ref_ptr<osg::Group> m_root;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> m_links;
};

/// A grid of lines on the z = 0 plane with world axes at the origin.
osg::ref_ptr<osg::Node> makeGroundGrid(double halfExtent, double spacing);

} // namespace gw::scene
