#pragma once
/// The main of a standalone node (src/nodes): ros::init, the node class on the
/// global and private NodeHandles, ros::spin. A node that cannot start logs
/// ROS_FATAL with the reason and exits with the tools' codes (README, "Exit codes"):
/// 2 for a file that cannot be read (core::IoError), 4 out of memory (std::bad_alloc),
/// 1 for anything else (a bad parameter, most often).
///
/// Before anything else it sets the process's malloc policy
/// (detection/process_malloc_policy.h): a node at 10 Hz frees and allocates the same
/// image-sized buffers every frame (roscpp's receive buffers, the messages, OpenCV's
/// images), and with malloc's defaults each of them comes back from the kernel as fresh
/// pages, hundreds of page faults a frame (docs/benchmarks.md, "Soak"). The nodelets run
/// in a manager that is not ours and keep malloc's defaults.
#include <exception>
#include <new>

#include <ros/ros.h>

#include "oneshot_calib/detection/process_malloc_policy.h"
#include "oneshot_calib/errors.h"

namespace oneshot_calib {

constexpr int kNodeExitBadParameter = 1;
constexpr int kNodeExitUnreadableFile = 2;
constexpr int kNodeExitOutOfMemory = 4;

template <typename Node>
int runNode(int argc, char** argv, const char* name) {
  core::applyProcessMallocPolicy();
  ros::init(argc, argv, name);
  // Outlives the node: when the last NodeHandle goes, roscpp shuts down, rosconsole
  // with it, and the ROS_FATAL below would print nothing.
  const ros::NodeHandle nh;
  try {
    Node node(nh, ros::NodeHandle("~"));
    ros::spin();
  } catch (const core::IoError& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return kNodeExitUnreadableFile;
  } catch (const std::bad_alloc&) {
    ROS_FATAL("%s: out of memory", name);
    return kNodeExitOutOfMemory;
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return kNodeExitBadParameter;
  } catch (...) {
    ROS_FATAL("%s: unknown exception", name);
    return kNodeExitBadParameter;
  }
  return 0;
}

}  // namespace oneshot_calib
