// A minimal stand-in for BehaviorTree.CPP 4's <behaviortree_cpp/bt_factory.h>, for compiling
// the header of `obtea export --format btcpp-nodes` where BehaviorTree.CPP is not installed.
// It declares only what that header uses, with BehaviorTree.CPP 4's names and signatures:
// NodeStatus, NodeConfig, PortsList / InputPort, Expected, RuntimeError, TreeNode::getInput,
// ConditionNode, StatefulActionNode, NodeBuilder, BehaviorTreeFactory::registerBuilder<T>,
// instantiateTreeNode and manifests.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace BT {

enum class NodeStatus { IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED };

class RuntimeError : public std::runtime_error {
 public:
  template <typename... Args>
  explicit RuntimeError(const Args&... args) : std::runtime_error(concat(args...)) {}

 private:
  template <typename... Args>
  static std::string concat(const Args&... args) {
    std::ostringstream out;
    (out << ... << args);
    return out.str();
  }
};

template <typename T>
class Expected {
 public:
  Expected(T value) : ok_(true), value_(std::move(value)) {}
  static Expected failure(std::string error) {
    Expected result{T{}};
    result.ok_ = false;
    result.error_ = std::move(error);
    return result;
  }
  explicit operator bool() const { return ok_; }
  const T& value() const {
    if (!ok_) throw RuntimeError(error_);
    return value_;
  }
  const std::string& error() const { return error_; }

 private:
  bool ok_;
  T value_;
  std::string error_;
};

struct PortInfo {
  std::string type;
  std::string description;
};
using PortsList = std::unordered_map<std::string, PortInfo>;

template <typename T>
std::pair<std::string, PortInfo> InputPort(const std::string& name, const std::string& description = {}) {
  return {name, PortInfo{"input", description}};
}

struct NodeConfig {
  std::unordered_map<std::string, std::string> input_ports;
};

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config) : name_(std::move(name)), config_(std::move(config)) {}
  virtual ~TreeNode() = default;
  const std::string& name() const { return name_; }
  NodeStatus status() const { return status_; }
  virtual NodeStatus tick() = 0;
  virtual void halt() {}
  NodeStatus executeTick() { return status_ = tick(); }
  void haltNode() {
    halt();
    status_ = NodeStatus::IDLE;
  }
  template <typename T>
  Expected<T> getInput(const std::string& key) const {
    auto found = config_.input_ports.find(key);
    if (found == config_.input_ports.end()) return Expected<T>::failure("no port " + key);
    return Expected<T>(found->second);
  }

 protected:
  NodeStatus status_ = NodeStatus::IDLE;

 private:
  std::string name_;
  NodeConfig config_;
};

class ConditionNode : public TreeNode {
 public:
  ConditionNode(const std::string& name, const NodeConfig& config) : TreeNode(name, config) {}
};

class StatefulActionNode : public TreeNode {
 public:
  StatefulActionNode(const std::string& name, const NodeConfig& config) : TreeNode(name, config) {}
  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;
  NodeStatus tick() override { return status_ == NodeStatus::RUNNING ? onRunning() : onStart(); }
  void halt() override {
    if (status_ == NodeStatus::RUNNING) onHalted();
  }
};

using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const std::string&, const NodeConfig&)>;

struct TreeNodeManifest {
  std::string registration_ID;
  PortsList ports;
};

class BehaviorTreeFactory {
 public:
  template <typename T>
  void registerBuilder(const std::string& ID, const NodeBuilder& builder) {
    manifests_[ID] = TreeNodeManifest{ID, T::providedPorts()};
    builders_[ID] = builder;
  }
  std::unique_ptr<TreeNode> instantiateTreeNode(const std::string& name, const std::string& ID,
                                                const NodeConfig& config) const {
    return builders_.at(ID)(name, config);
  }
  const std::map<std::string, TreeNodeManifest>& manifests() const { return manifests_; }

 private:
  std::map<std::string, TreeNodeManifest> manifests_;
  std::map<std::string, NodeBuilder> builders_;
};

}  // namespace BT
