#include "exit_codes.hpp"

#include <iostream>
#include <stdexcept>

#include "terraclean/scenario/file_io.hpp"
#include "terraclean/scenario/generator.hpp"
#include "terraclean/scenario/problem.hpp"
#include "terraclean/vision/calibration.hpp"
#include "terraclean/vision/frame_source.hpp"

namespace terraclean::apps {

int run_reporting_errors(const std::function<int()>& command) {
  try {
    return command();
  } catch (const scenario::ScenarioError& error) {
    std::cerr << error.what() << '\n';
    return kBadInput;
  } catch (const scenario::GeneratorError& error) {
    std::cerr << "terraclean generate: " << error.what() << '\n';
    return kBadInput;
  } catch (const vision::CalibrationError& error) {
    std::cerr << "terraclean: " << error.what() << '\n';
    return kBadInput;
  } catch (const vision::CameraError& error) {
    std::cerr << "terraclean: " << error.what() << '\n';
    return kBadInput;
  } catch (const std::invalid_argument& error) {
    std::cerr << "terraclean: " << error.what() << '\n';
    return kBadInput;
  } catch (const scenario::FileError& error) {
    // Files that cannot be read or written: the message names the path.
    std::cerr << "terraclean: " << error.what() << '\n';
    return kBadInput;
  } catch (const std::exception& error) {
    std::cerr << "terraclean: internal error: " << error.what() << '\n';
    return kInternal;
  }
}

}  // namespace terraclean::apps
