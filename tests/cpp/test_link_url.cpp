// Link URLs: what parses, and the messages for what does not.

#include <gtest/gtest.h>

#include <string>

#include "terraclean/link/link_url.hpp"
#include "terraclean/link/udp_link.hpp"

namespace {

using namespace terraclean::link;

std::string error_of(const std::string& url) {
  try {
    parse_link_url(url);
  } catch (const LinkError& error) {
    return error.what();
  }
  return "";
}

TEST(LinkUrl, UdpConnect) {
  const LinkUrl url = parse_link_url("udp://192.168.4.1:14550");
  EXPECT_EQ(url.kind, LinkUrl::Kind::kUdpConnect);
  EXPECT_EQ(url.host, "192.168.4.1");
  EXPECT_EQ(url.port, 14550);
}

TEST(LinkUrl, UdpIpv6InBrackets) {
  const LinkUrl url = parse_link_url("udp://[::1]:9000");
  EXPECT_EQ(url.host, "::1");
  EXPECT_EQ(url.port, 9000);
}

TEST(LinkUrl, UdpListenOnEveryInterface) {
  const LinkUrl url = parse_link_url("udp-listen://:14550");
  EXPECT_EQ(url.kind, LinkUrl::Kind::kUdpListen);
  EXPECT_EQ(url.host, "");
  EXPECT_EQ(url.port, 14550);
  EXPECT_EQ(parse_link_url("udp-listen://127.0.0.1:0").port, 0);
}

TEST(LinkUrl, SerialWithAndWithoutBaud) {
  const LinkUrl usb = parse_link_url("serial:/dev/ttyUSB0");
  EXPECT_EQ(usb.kind, LinkUrl::Kind::kSerial);
  EXPECT_EQ(usb.path, "/dev/ttyUSB0");
  EXPECT_EQ(usb.baud, 115200);
  const LinkUrl bluetooth = parse_link_url("serial:/dev/rfcomm0?baud=921600");
  EXPECT_EQ(bluetooth.path, "/dev/rfcomm0");
  EXPECT_EQ(bluetooth.baud, 921600);
}

TEST(LinkUrl, BadUrlsAreRejectedNamingTheValue) {
  struct Case {
    const char* url;
    const char* says;
  };
  const Case cases[] = {
      {"tcp://robot:80", "unknown scheme"},
      {"", "unknown scheme"},
      {"udp://robot", "missing \":PORT\" in \"robot\""},
      {"udp://:14550", "missing host"},
      {"udp://robot:", "port must be 1..65535, got \"\""},
      {"udp://robot:99999", "port must be 1..65535, got \"99999\""},
      {"udp://robot:0", "got \"0\""},
      {"udp://robot:12ab", "got \"12ab\""},
      {"udp://robot:-1", "got \"-1\""},
      {"udp://::1:80", "needs brackets, got \"::1\""},
      {"udp://[::1:80", "unclosed '['"},
      {"udp://robot/x:80", "bad host \"robot/x\""},
      {"udp-listen://:70000", "port must be 0..65535, got \"70000\""},
      {"serial:", "missing device path"},
      {"serial:ttyUSB0", "must be absolute, got \"ttyUSB0\""},
      {"serial:/dev/ttyUSB0?baud=12345", "unsupported baud rate \"12345\""},
      {"serial:/dev/ttyUSB0?baud=fast", "unsupported baud rate \"fast\""},
      {"serial:/dev/ttyUSB0?baud=", "unsupported baud rate \"\""},
      {"serial:/dev/ttyUSB0?speed=9600", "unknown option \"speed\""},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.url);
    EXPECT_NE(message.find(std::string("link URL \"") + c.url + "\""), std::string::npos)
        << c.url << " -> " << message;
    EXPECT_NE(message.find(c.says), std::string::npos) << c.url << " -> " << message;
  }
}

TEST(MakeLink, OpensUdpLinks) {
  const auto listener = make_link("udp-listen://127.0.0.1:0");
  EXPECT_EQ(listener->describe(), "udp-listen://127.0.0.1:0");
  const auto sender = make_link("udp://127.0.0.1:9");
  EXPECT_EQ(sender->describe(), "udp://127.0.0.1:9");
}

TEST(MakeLink, NamesAMissingSerialDevice) {
  try {
    make_link("serial:/dev/terraclean-no-such-tty?baud=9600");
    FAIL() << "opened a device that does not exist";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/terraclean-no-such-tty"), std::string::npos) << error.what();
  }
}

TEST(MakeLink, RejectsAFileThatIsNotATerminal) {
  try {
    make_link("serial:/dev/null");
    FAIL() << "configured /dev/null as a serial line";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find("not a serial device"), std::string::npos) << error.what();
  }
}

TEST(MakeLink, NamesAnUnresolvableHost) {
  try {
    make_link("udp://no-such-host.invalid:9");
    FAIL() << "resolved a .invalid host";
  } catch (const LinkError& error) {
    EXPECT_NE(std::string(error.what()).find("no-such-host.invalid"), std::string::npos) << error.what();
  }
}

}  // namespace
