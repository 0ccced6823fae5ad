// Registers the generated node types, makes one node of each with the port values the test
// gives, ticks it (again while RUNNING), and prints what the Robot was asked:
// "<ID> <call> <name> <args...> -> <status>"; every action is then started again and halted.
#include <iostream>
#include <string>
#include <vector>

#include "nodes.hpp"

namespace {

const char* text(BT::NodeStatus status) {
  switch (status) {
    case BT::NodeStatus::SUCCESS: return "SUCCESS";
    case BT::NodeStatus::FAILURE: return "FAILURE";
    case BT::NodeStatus::RUNNING: return "RUNNING";
    default: return "IDLE";
  }
}

void print(const std::string& call, const std::string& name, const std::vector<std::string>& args) {
  std::cout << call << " " << name;
  for (const auto& arg : args) std::cout << " " << arg;
}

class Recorder : public obtea::Robot {
 public:
  bool holds(const std::string& predicate, const std::vector<std::string>& args) override {
    print("holds", predicate, args);
    return args.size() % 2 == 0;
  }
  BT::NodeStatus start(const std::string& action, const std::vector<std::string>& args) override {
    print("start", action, args);
    return BT::NodeStatus::RUNNING;
  }
  BT::NodeStatus running(const std::string& action, const std::vector<std::string>& args) override {
    print("running", action, args);
    return BT::NodeStatus::SUCCESS;
  }
  void halt(const std::string& action, const std::vector<std::string>& args) override {
    print("halt", action, args);
  }
};

}  // namespace

int main() {
  Recorder robot;
  BT::BehaviorTreeFactory factory;
  obtea::registerNodes(factory, robot);
  for (const auto& [id, manifest] : factory.manifests()) {
    BT::NodeConfig config;
    for (const auto& [port, info] : manifest.ports) config.input_ports[port] = "<" + port + ">";
    auto node = factory.instantiateTreeNode(id, id, config);
    for (int tick = 0; tick < 2 && (tick == 0 || node->status() == BT::NodeStatus::RUNNING); ++tick) {
      std::cout << id << " ";
      auto status = node->executeTick();
      std::cout << " -> " << text(status) << "\n";
    }
    if (dynamic_cast<BT::StatefulActionNode*>(node.get()) != nullptr) {  // started, then pre-empted
      std::cout << id << " ";
      node->executeTick();
      std::cout << ", ";
      node->haltNode();
      std::cout << "\n";
    }
  }
  // a missing port is an error that names the node and the port
  for (const auto& [id, manifest] : factory.manifests()) {
    if (manifest.ports.empty()) continue;
    try {
      factory.instantiateTreeNode("bare", id, BT::NodeConfig{})->executeTick();
    } catch (const BT::RuntimeError& error) {
      std::cout << "error " << error.what() << "\n";
    }
    break;
  }
  return 0;
}
