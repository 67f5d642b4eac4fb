// The groups of checks of the semihosting test image.
#pragma once

namespace magav::apps {

void RunProtocolChecks();
void RunArithmeticChecks();
void RunFirmwareChecks();
void RunTimerChecks();
void MeasureSamplePath();

}  // namespace magav::apps
