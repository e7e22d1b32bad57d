#pragma once
/// Test-node helper: sets dynamic_reconfigure parameters of a node through its
/// ~set_parameters service, as rqt_reconfigure and dynparam do.
#include <dynamic_reconfigure/Reconfigure.h>
#include <ros/ros.h>

#include <string>

namespace oneshot_calib::testing_support {

/// One parameter of each kind may be given; false if the service is missing or the call fails.
inline bool reconfigure(const std::string& node, const dynamic_reconfigure::Config& config) {
  ros::ServiceClient client = ros::NodeHandle().serviceClient<dynamic_reconfigure::Reconfigure>(node + "/set_parameters");
  if (!client.waitForExistence(ros::Duration(10.0))) return false;
  dynamic_reconfigure::Reconfigure call;
  call.request.config = config;
  return client.call(call);
}

/// A parameter message (dynamic_reconfigure::IntParameter, StrParameter, ...).
template <typename Parameter, typename Value>
Parameter named(const std::string& name, const Value& value) {
  Parameter parameter;
  parameter.name = name;
  parameter.value = value;
  return parameter;
}

inline dynamic_reconfigure::Config intParameter(const std::string& name, int value) {
  dynamic_reconfigure::Config config;
  config.ints.push_back(named<dynamic_reconfigure::IntParameter>(name, value));
  return config;
}

inline dynamic_reconfigure::Config stringParameter(const std::string& name, const std::string& value) {
  dynamic_reconfigure::Config config;
  config.strs.push_back(named<dynamic_reconfigure::StrParameter>(name, value));
  return config;
}

}  // namespace oneshot_calib::testing_support
