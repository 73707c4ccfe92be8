// Opening real loopback LinkEndpoints for the socket-level runtime tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "wheeltwin/runtime/link_endpoint.hpp"

namespace wheeltwin::runtime::testing {

/// An endpoint bound to loopback port bind, sending to peer; a failed open fails the test.
inline std::unique_ptr<LinkEndpoint> open_endpoint(std::uint16_t bind, std::uint16_t peer,
                                                   const LinkKey& key) {
  EndpointConfig c;
  c.bind_port = bind;
  c.peer_port = peer;
  std::string err;
  auto ep = LinkEndpoint::open(c, key, &err);
  EXPECT_TRUE(ep) << err;
  return ep;
}

}  // namespace wheeltwin::runtime::testing
