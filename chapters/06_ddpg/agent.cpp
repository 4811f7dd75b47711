// Two parts of a gradient step that every agent shares (agent.hpp). Their composition, Agent::train,
// is exercise 6.3 (solutions/06_ddpg/ddpg.cpp).
#include "06_ddpg/agent.hpp"

#include "nn/params.hpp"

namespace ch06 {

float Agent::actor_step(const rl::Batch& b) { return actor_update(actor(), actor_optimizer(), actor_critic(), b.obs); }

void Agent::update_critic_targets() {
  for (const CriticPair& c : critics()) polyak_update(*c.target, *c.online, tau());
}

}  // namespace ch06
