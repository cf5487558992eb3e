// A node's parameter files without a master: the dictionary that
// `<rosparam command="load" file="FILE"/>` puts into the node's private namespace, as an
// XmlRpcValue struct for ParamLoader (params.h). For offline tools that must run with the
// configuration a node ran with (nav_kalman's localize_bag).
//
// Scalars are typed as roslaunch types them (PyYAML, YAML 1.1), so that a file gives the
// same values, and the same type errors, offline and on the parameter server:
//   1.5, 1.0e-6, .5, .inf       double      1e-6, 1.0e6 (no dot, or no exponent sign): string
//   3, +3, 0x1f, 010 (octal), 0b11, 1_000, 1:30 (base 60)        int (32-bit)
//   true, yes, on, False, NO, off, ...     bool                'quoted', "1.0", other text: string
//   ~, null, nothing: an error (the parameter server holds no null); so are timestamps,
//   binary data and tags other than !!str, !!int, !!float, !!bool, !!seq, !!map.
// rosparam's deg(N) / rad(N) (and !degrees / !radians) are read for a plain number N.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>

#include <string>

#include "nav_ros_util/ros/params.h"

namespace nav_ros_util {

/// An empty dictionary (XmlRpcValue() is no struct but "invalid").
XmlRpc::XmlRpcValue emptyParams();

/// The parameters of a YAML file whose top level is a dictionary (an empty file: none).
/// Nested dictionaries become nested structs, sequences arrays. Throws ParamError naming
/// the file (and the key, or the line and column of a syntax error): a missing or
/// unreadable file, invalid YAML, a top level that is not a dictionary, an unsupported
/// value.
XmlRpc::XmlRpcValue loadParamFile(const std::string& path);

/// The same for YAML text; `source` names it in messages.
XmlRpc::XmlRpcValue parseParamYaml(const std::string& text, const std::string& source);

/// One value given as YAML text (the VALUE of a command line's NAME:=VALUE), typed as
/// above: "0.5" double, "always" string, "'1'" string, "true" bool. `key` names it in
/// messages. Throws ParamError (also for an empty VALUE: write '' for an empty string).
XmlRpc::XmlRpcValue parseParamValue(const std::string& text, const std::string& key);

/// Sets `value` at `key` ("a" or "a/b/c") in the struct `*params`, as roslaunch sets
/// parameters: a dictionary value is unrolled into its leaves, so that dictionaries merge
/// key by key and an empty one sets nothing; any other value replaces what was there.
void setParam(XmlRpc::XmlRpcValue* params, const std::string& key,
              const XmlRpc::XmlRpcValue& value);

/// Every key of the struct `more` (an invalid value counts as empty) set into `*params`
/// (setParam): a later file overrides an earlier one key by key.
void mergeParams(XmlRpc::XmlRpcValue* params, const XmlRpc::XmlRpcValue& more);

}  // namespace nav_ros_util
