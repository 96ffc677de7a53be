// The module-level files of a generated project: types, channels, the RoboticPlatform
// interface and its scripted implementation, the machines, the Module class and main.
#pragma once

#include <string>

#include "codegen/module_plan.h"

namespace rc::codegen {

std::string emitTypesHeader(ModulePlan& plan);            // generated/types.h
std::string emitFunctionsHeader(ModulePlan& plan);        // generated/functions.h
std::string emitPlatformHeader(ModulePlan& plan);         // generated/platform.h
std::string emitScriptedPlatform(ModulePlan& plan);       // generated/scripted_platform.h
std::string emitChannelsHeader(ModulePlan& plan);         // generated/channels.h
std::string emitModuleHeader(ModulePlan& plan);           // generated/module.h
std::string emitMain(ModulePlan& plan);                   // generated/main.cpp
std::string emitCMakeLists(ModulePlan& plan, const std::string& platformDir);  // CMakeLists.txt
std::string emitUserPlatform(ModulePlan& plan);           // platform/user_platform.cpp (skeleton)
std::string emitUserFunctions(ModulePlan& plan);          // platform/functions.cpp (skeleton)
std::string emitUserGenericFunctions(ModulePlan& plan);   // platform/generic_functions.h (skeleton)
bool hasGenericFunctions(const ModulePlan& plan);
std::string emitReadme(ModulePlan& plan);                 // README.md

}  // namespace rc::codegen
