// The robot link in Python: terraclean.RobotLink, the PC end of the radio
// link (docs/protocol.md), for scripts that drive the robot or robot-sim
// directly. Sends and receives run with the GIL released.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "json_convert.hpp"
#include "terraclean/link/counters_json.hpp"
#include "terraclean/link/link_url.hpp"
#include "terraclean/link/robot_connection.hpp"
#include "terraclean/link/signing_key_file.hpp"

namespace terraclean::bindings {
namespace py = pybind11;
using namespace pybind11::literals;

namespace {

[[noreturn]] void raise_os_error(const std::string& message) {
  PyErr_SetString(PyExc_OSError, message.c_str());
  throw py::error_already_set();
}

/// A key given as 32 bytes or as 64 hexadecimal digits.
firmware::SigningKey key_of(const py::object& key) {
  if (py::isinstance<py::bytes>(key)) {
    const std::string bytes = key.cast<std::string>();
    if (bytes.size() != firmware::kSigningKeySize) {
      throw py::value_error("key must be 32 bytes, got " + std::to_string(bytes.size()));
    }
    firmware::SigningKey out;
    for (std::size_t i = 0; i < bytes.size(); ++i) out.bytes[i] = static_cast<std::uint8_t>(bytes[i]);
    return out;
  }
  if (py::isinstance<py::str>(key)) {
    try {
      return link::parse_signing_key(key.cast<std::string>(), "key");
    } catch (const std::invalid_argument& error) {
      throw py::value_error(error.what());
    }
  }
  throw py::type_error("key must be 32 bytes, a string of 64 hexadecimal digits, or None");
}

firmware::StopReason reason_of(const std::string& reason) {
  if (reason == "requested") return firmware::StopReason::kRequested;
  if (reason == "shutdown") return firmware::StopReason::kShutdown;
  if (reason == "emergency") return firmware::StopReason::kEmergency;
  throw py::value_error("reason must be requested, shutdown or emergency, got '" + reason + "'");
}

py::dict telemetry_dict(const firmware::Telemetry& t, std::uint8_t sequence) {
  namespace bit = firmware::status;
  return py::dict("time_ms"_a = t.time_ms, "left_ticks"_a = t.left_ticks, "right_ticks"_a = t.right_ticks,
                  "x"_a = t.x, "y"_a = t.y, "theta"_a = t.theta, "left_speed"_a = t.left_speed,
                  "right_speed"_a = t.right_speed, "battery_mv"_a = t.battery_mv, "status"_a = t.status,
                  "rx_errors"_a = t.rx_errors, "last_command_seq"_a = t.last_command_seq, "sequence"_a = sequence,
                  "watchdog_stopped"_a = (t.status & bit::kWatchdogStop) != 0,
                  "stop_holds"_a = (t.status & bit::kStopped) != 0, "clamped"_a = (t.status & bit::kClamped) != 0,
                  "signing"_a = (t.status & bit::kSigning) != 0);
}

/// The PC end of the link, as Python sees it.
class RobotLink {
 public:
  RobotLink(const std::string& url, const py::object& key) : url_(url) {
    link::ConnectionConfig config;
    if (!key.is_none()) config.signing_key = key_of(key);
    std::unique_ptr<link::Link> transport;
    try {
      transport = link::make_link(url);
    } catch (const link::LinkError& error) {
      throw py::value_error(error.what());
    }
    connection_ = std::make_unique<link::RobotConnection>(std::move(transport), config);
  }

  std::uint8_t drive(double left, double right, int duration_ms) {
    if (!std::isfinite(left) || !std::isfinite(right)) {
      throw py::value_error("wheel speeds must be finite, got " + std::to_string(left) + ", " + std::to_string(right));
    }
    if (duration_ms < 0 || duration_ms > 65535) {
      throw py::value_error("duration_ms must be 0..65535, got " + std::to_string(duration_ms));
    }
    auto& connection = open();
    py::gil_scoped_release release;
    try {
      const std::uint8_t sequence = connection.send_wheel_speeds(static_cast<float>(left), static_cast<float>(right),
                                                                 static_cast<std::uint16_t>(duration_ms));
      ++commands_sent_;
      return sequence;
    } catch (const link::LinkError& error) {
      py::gil_scoped_acquire acquire;
      raise_os_error(error.what());
    }
  }

  /// Sends STOP until acknowledged (up to 3 times, 50 ms each); true when it was.
  bool stop(const std::string& reason_name) {
    const firmware::StopReason reason = reason_of(reason_name);
    auto& connection = open();
    py::gil_scoped_release release;
    try {
      for (int attempt = 0; attempt < 3; ++attempt) {
        const std::uint8_t sequence = connection.send_stop(reason);
        ++stops_sent_;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
        while (std::chrono::steady_clock::now() < deadline) {
          const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
          const std::optional<link::ReceivedMessage> received = connection.receive(left);
          if (!received) break;
          if (const auto* ack = std::get_if<firmware::Acknowledgement>(&received->message)) {
            ++acknowledgements_;
            if (ack->message_id == static_cast<std::uint8_t>(firmware::MessageId::kStop) && ack->sequence == sequence) {
              return true;
            }
          } else {
            note(*received);
          }
        }
      }
      return false;
    } catch (const link::LinkError& error) {
      py::gil_scoped_acquire acquire;
      raise_os_error(error.what());
    }
  }

  py::object telemetry(double timeout) {
    if (!(timeout >= 0.0 && std::isfinite(timeout))) {
      throw py::value_error("timeout must be >= 0 s, got " + std::to_string(timeout));
    }
    auto& connection = open();
    std::optional<firmware::Telemetry> telemetry;
    std::uint8_t sequence = 0;
    {
      py::gil_scoped_release release;
      try {
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(timeout));
        for (;;) {
          const auto left =
              std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
          const std::optional<link::ReceivedMessage> received =
              connection.receive(left.count() > 0 ? left : std::chrono::milliseconds(0));
          if (!received) break;
          note(*received);
          if (const auto* t = std::get_if<firmware::Telemetry>(&received->message)) {
            telemetry = *t;
            sequence = received->sequence;
            break;
          }
        }
      } catch (const link::LinkError& error) {
        py::gil_scoped_acquire acquire;
        raise_os_error(error.what());
      }
    }
    if (!telemetry) return py::none();
    return telemetry_dict(*telemetry, sequence);
  }

  py::dict counters() const {
    const firmware::LinkCounters none;
    const firmware::LinkCounters& c = connection_ ? connection_->counters() : none;
    py::dict counters(to_python(link::counters_json(c)));
    counters["commands_sent"] = commands_sent_;
    counters["stops_sent"] = stops_sent_;
    counters["telemetry_received"] = telemetry_received_;
    counters["acknowledgements"] = acknowledgements_;
    return counters;
  }

  /// Stops the robot (once) and closes the link.
  void close() {
    if (!connection_) return;
    try {
      stop("shutdown");
    } catch (const py::error_already_set&) {
      // the link failed: the robot's watchdog stops it
    }
    connection_.reset();
  }

  bool closed() const { return connection_ == nullptr; }
  const std::string& url() const { return url_; }

 private:
  link::RobotConnection& open() {
    if (!connection_) throw py::value_error("RobotLink " + url_ + " is closed");
    return *connection_;
  }
  void note(const link::ReceivedMessage& received) {
    if (std::holds_alternative<firmware::Telemetry>(received.message)) ++telemetry_received_;
    if (std::holds_alternative<firmware::Acknowledgement>(received.message)) ++acknowledgements_;
  }

  std::string url_;
  std::unique_ptr<link::RobotConnection> connection_;
  std::uint64_t commands_sent_ = 0;
  std::uint64_t stops_sent_ = 0;
  std::uint64_t telemetry_received_ = 0;
  std::uint64_t acknowledgements_ = 0;
};

}  // namespace

void bind_link(py::module_& module) {
  py::class_<RobotLink>(module, "RobotLink", R"doc(
The PC end of the robot link (docs/protocol.md): wheel-speed commands out,
telemetry back, over UDP or a serial line.

>>> with terraclean.RobotLink("udp://127.0.0.1:14550") as robot:   # doctest: +SKIP
...     robot.drive(0.1, 0.1)            # [m/s], held until the robot's watchdog (200 ms)
...     robot.telemetry(timeout=0.1)     # a dict, or None

url: ``udp://HOST:PORT``, ``udp-listen://HOST:PORT`` or ``serial:/dev/X?baud=N``.
key: None, 32 bytes, or 64 hexadecimal digits: sign every frame, require signed replies.
Leaving the ``with`` block (or ``close()``) sends STOP first.
)doc")
      .def(py::init<const std::string&, const py::object&>(), "url"_a, "key"_a = py::none())
      .def("drive", &RobotLink::drive, "left"_a, "right"_a, "duration_ms"_a = 0,
           "Sends wheel speeds [m/s] held for duration_ms [ms] (0: until the watchdog); returns the sequence number.")
      .def("stop", &RobotLink::stop, "reason"_a = "requested",
           "Sends STOP (requested, shutdown or emergency) until acknowledged, up to 3 times; True when it was.")
      .def("telemetry", &RobotLink::telemetry, "timeout"_a = 0.1,
           "Waits up to timeout [s] for the next telemetry; a dict of its fields, or None.")
      .def_property_readonly("counters", &RobotLink::counters,
                             "Receive counters (frames from the robot) and counts of what was sent, as a dict.")
      .def_property_readonly("url", &RobotLink::url)
      .def_property_readonly("closed", &RobotLink::closed)
      .def("close", &RobotLink::close, "Sends STOP and closes the link; later calls do nothing.")
      .def("__enter__", [](RobotLink& self) -> RobotLink& { return self; }, py::return_value_policy::reference)
      .def("__exit__", [](RobotLink& self, const py::object&, const py::object&, const py::object&) { self.close(); })
      .def("__repr__", [](const RobotLink& self) {
        return "RobotLink('" + self.url() + "'" + (self.closed() ? ", closed)" : ")");
      });
}

}  // namespace terraclean::bindings
