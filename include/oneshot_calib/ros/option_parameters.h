#pragma once
/// Reading an option struct of the schema (io/option_schema.h) from private parameters:
/// every field `name` is the parameter ~name, of any type its text form allows
/// (numbers, true/false, strings such as "1242x375" or "huber").
#include <string>

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib {

/// The parameter's value as the schema's text ("0.8", "40", "true", "huber"); throws
/// core::InvalidInputError naming it for lists and maps.
std::string parameterText(const std::string& name, XmlRpc::XmlRpcValue& value);

/// Sets every field of `options` that has a private parameter in `pnh`; the others
/// keep their values. Throws core::InvalidInputError naming the parameter, its value
/// and the valid range for a value out of range or of the wrong type.
template <typename Options>
void readOptionParameters(const ros::NodeHandle& pnh, Options* options) {
  forEachOption(*options, [&pnh](const core::OptionSpec& spec, auto& field) {
    XmlRpc::XmlRpcValue value;
    if (pnh.getParam(spec.name, value)) core::setOption(spec, field, parameterText(spec.name, value));
  });
}

}  // namespace oneshot_calib
