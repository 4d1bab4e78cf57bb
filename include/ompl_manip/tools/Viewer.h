/* ompl_manip — the web viewer's pages (`ompl-manip view`): a scenario's world and a path, drawn by
 * three.js in a browser opened on the page from disk (no server).
 *
 * writeViewer() writes one folder:
 *
 *   index.html     the page (viewer/web/viewer.html)
 *   viewer.js      the viewer (viewer/web/viewer.js: scene, play/pause, time slider, speed, the
 *                  current transition and graph state, gripper/handle frames and contact polygons
 *                  toggled on and off, an orbiting camera, and a test hook)
 *   three.min.js   three.js, fetched at build time by npm at the version pinned in
 *                  viewer/package-lock.json
 *   scene.js       the data: `window.OMPL_MANIP_VIEW = {...}` (a script, not a JSON file: a page
 *                  opened from disk may not fetch files): every link with its collision geometry
 *                  (boxes, cylinders, spheres, and meshes as triangles, read by assimp with their
 *                  scale), the documentation's grippers, handles and contact polygons in their
 *                  links' frames, and the frames of the path: the world pose of every link at each
 *                  state, with its segment, transition and graph state.
 *
 * With no path, the frames are the start and the goal configurations (a goal region: the start
 * only).
 */
#ifndef OMPL_MANIP_TOOLS_VIEWER_
#define OMPL_MANIP_TOOLS_VIEWER_

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ompl_manip
{
    namespace tools
    {
        class ScenarioWorld;

        /** \brief One state of a path to show. */
        struct ViewerState
        {
            Eigen::VectorXd q;
            std::string transition;  ///< may be empty
            std::string state;       ///< graph state, may be empty
            int segment{-1};
        };

        /** \brief The "states" of a path file (`ompl-manip plan`'s <name>_path.json: q, transition, state or
            graph_state, segment). Throws std::runtime_error naming the file, the state and the value
            when the file cannot be read, a configuration does not have nq numbers, or a number is not
            finite. */
        std::vector<ViewerState> readPathStates(const std::string &file, int nq);

        struct ViewerOptions
        {
            std::string outputDirectory;  ///< created if missing
            /** Frames of the page at most (states are subsampled evenly beyond; the first and last kept). */
            std::size_t maxFrames{2000};
            /** Where viewer.html, viewer.js and three.min.js are; empty: viewerAssetsDirectory(). */
            std::string assetsDirectory;
        };

        /** \brief The directory of the viewer's files: <datadir>/ompl_manip/viewer (util/InstallLayout.h). */
        std::string viewerAssetsDirectory();

        /** \brief Write the page of `world` and `states` (empty: start and goal); returns the path of
            index.html. Throws std::runtime_error naming the file that cannot be read or written. */
        std::string writeViewer(const ScenarioWorld &world, const std::vector<ViewerState> &states,
                                const ViewerOptions &options);
    }  // namespace tools
}  // namespace ompl_manip

#endif
