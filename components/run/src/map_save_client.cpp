// Save requests (see map_save_client.hpp). Both topics are lossless (reliable, transient-local):
// the request waits for the server's reader, and a response written before our reader matched is
// still delivered; responses are told apart by request id.
#include "run/map_save_client.hpp"

#include <unistd.h>

#include <algorithm>

#include "common/topics.hpp"

namespace ddslam::run {

std::optional<ddslam_msgs::msg::dds_::SaveMapResponse_> RequestMapSave(transport::Node& node, const std::string& prefix,
                                                                       const std::string& mode,
                                                                       std::chrono::nanoseconds timeout,
                                                                       std::string& why) {
  using Response = ddslam_msgs::msg::dds_::SaveMapResponse_;
  const uint64_t id = (static_cast<uint64_t>(getpid()) << 32) ^
                      static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  std::optional<Response> answer;
  auto& responses = node.Subscribe<Response>(topics::kSaveMapResponse, transport::QosProfile::kLossless,
                                             [&](const Response& r, const transport::MessageInfo&) {
                                               if (r.request_id() == id) answer = r;
                                             });
  (void)responses;
  auto requests = node.CreatePublisher<ddslam_msgs::msg::dds_::SaveMapRequest_>(topics::kSaveMapRequest,
                                                                                transport::QosProfile::kLossless);
  const auto start = std::chrono::steady_clock::now();
  if (!node.SpinUntil([&] { return requests->MatchedCount() > 0; }, timeout)) {
    why = "no map server subscribes " + requests->topic();
    return std::nullopt;
  }
  ddslam_msgs::msg::dds_::SaveMapRequest_ request;
  request.request_id(id);
  request.path_prefix(prefix);
  request.mode(mode);
  if (!requests->Publish(request)) {
    why = "the save request could not be sent";
    return std::nullopt;
  }
  const auto left = timeout - (std::chrono::steady_clock::now() - start);
  if (!node.SpinUntil([&] { return answer.has_value(); }, std::max(left, std::chrono::nanoseconds(0)))) {
    why = "the map server did not answer in time";
    return std::nullopt;
  }
  return answer;
}

}  // namespace ddslam::run
