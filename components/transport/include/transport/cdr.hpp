#pragma once
// Plain CDR (XCDR1, little-endian, 4-byte encapsulation header) for the generated message classes,
// through Fast CDR: the one serializer every backend's bytes come from.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace ddslam::transport {

// Serializes `message` into `out` (resized to fit exactly).
template <typename Message>
void SerializeCdr(const Message& message, std::vector<uint8_t>& out) {
  out.resize(Message::getCdrSerializedSize(message) + 4);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(out.data()), out.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  out.resize(cdr.getSerializedDataLength());
}

// Deserializes CDR bytes (header included) into `message`; on failure returns false and says why
// in `error`. Callers validate the bytes against the schema first (cdr_walker.hpp), so this only
// guards against what the walker cannot see.
template <typename Message>
bool DeserializeCdr(const uint8_t* data, size_t size, Message& message, std::string* error = nullptr) {
  try {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(const_cast<uint8_t*>(data)), size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    message.deserialize(cdr);
    return true;
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    if (error) *error = e.what();
  } catch (const std::exception& e) {
    if (error) *error = e.what();
  }
  return false;
}

}  // namespace ddslam::transport
