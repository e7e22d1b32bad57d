#include "oneshot_calib/ros/option_parameters.h"

#include "oneshot_calib/errors.h"

namespace oneshot_calib {

std::string parameterText(const std::string& name, XmlRpc::XmlRpcValue& value) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return core::optionText(static_cast<bool>(value));
    case XmlRpc::XmlRpcValue::TypeInt:
      return core::optionText(static_cast<int>(value));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return core::optionText(static_cast<double>(value));
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(value);
    default:
      throw core::InvalidInputError("parameter ~" + name + " must be a single value, not " + value.toXml());
  }
}

}  // namespace oneshot_calib
