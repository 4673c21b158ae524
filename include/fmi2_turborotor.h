/*
 * TurboRotor's own declarations of the FMI 2.0 Co-Simulation C interface.
 *
 * Written for this project from the FMI 2.0 specification (sections 2.1 and 4.2): the platform
 * types, the three enumerations with their specified values, the callback structure and one
 * function type per common and Co-Simulation function. build.rs feeds this file to bindgen; the
 * Rust exports in src/fmi/exports.rs are checked against the generated types at compile time.
 * Only types live here: the exported symbols themselves are defined in Rust.
 */
#ifndef TURBOROTOR_FMI2_H
#define TURBOROTOR_FMI2_H

#include <stddef.h>

/* ---- Platform types ("default" platform) ---------------------------------------------------- */

typedef void *fmi2Component;            /* handle of one FMU instance */
typedef void *fmi2ComponentEnvironment; /* importer data handed back in every callback */
typedef void *fmi2FMUstate;             /* handle of one saved instance state */
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

/* ---- Enumerations ---------------------------------------------------------------------------- */

typedef enum {
    fmi2OK = 0,
    fmi2Warning = 1,
    fmi2Discard = 2,
    fmi2Error = 3,
    fmi2Fatal = 4,
    fmi2Pending = 5
} fmi2Status;

typedef enum {
    fmi2ModelExchange = 0,
    fmi2CoSimulation = 1
} fmi2Type;

typedef enum {
    fmi2DoStepStatus = 0,
    fmi2PendingStatus = 1,
    fmi2LastSuccessfulTime = 2,
    fmi2Terminated = 3
} fmi2StatusKind;

/* ---- Callbacks supplied by the importer ------------------------------------------------------ */

/* `message` is a printf-style format string followed by its arguments. */
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment environment, fmi2String instanceName,
                                   fmi2Status status, fmi2String category, fmi2String message,
                                   ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t numberOfObjects, size_t objectSize);
typedef void (*fmi2CallbackFreeMemory)(void *block);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment environment, fmi2Status status);

typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

/* ---- Function types: common to Model Exchange and Co-Simulation ------------------------------ */

/* Inquiry */
typedef const char *fmi2GetTypesPlatformTYPE(void);
typedef const char *fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component instance, fmi2Boolean loggingOn,
                                           size_t nCategories, const fmi2String categories[]);

/* Life cycle */
typedef fmi2Component fmi2InstantiateTYPE(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions *functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn);
typedef void fmi2FreeInstanceTYPE(fmi2Component instance);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component instance, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component instance);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component instance);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component instance);
typedef fmi2Status fmi2ResetTYPE(fmi2Component instance);

/* Variable access */
typedef fmi2Status fmi2GetRealTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                   size_t nvr, fmi2Real value[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                      size_t nvr, fmi2Integer value[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                      size_t nvr, fmi2Boolean value[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                     size_t nvr, fmi2String value[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                   size_t nvr, const fmi2Real value[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                      size_t nvr, const fmi2Integer value[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                      size_t nvr, const fmi2Boolean value[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component instance, const fmi2ValueReference vr[],
                                     size_t nvr, const fmi2String value[]);

/* Saving, restoring and serializing the instance state */
typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component instance, fmi2FMUstate *state);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component instance, fmi2FMUstate state);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component instance, fmi2FMUstate *state);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component instance, fmi2FMUstate state,
                                                  size_t *size);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component instance, fmi2FMUstate state,
                                             fmi2Byte serializedState[], size_t size);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component instance,
                                               const fmi2Byte serializedState[], size_t size,
                                               fmi2FMUstate *state);

/* Partial derivatives */
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component instance,
                                                    const fmi2ValueReference unknownRefs[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference knownRefs[],
                                                    size_t nKnown, const fmi2Real knownSeeds[],
                                                    fmi2Real unknownSensitivities[]);

/* ---- Function types: Co-Simulation only ------------------------------------------------------ */

typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component instance,
                                                   const fmi2ValueReference vr[], size_t nvr,
                                                   const fmi2Integer order[],
                                                   const fmi2Real value[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component instance,
                                                    const fmi2ValueReference vr[], size_t nvr,
                                                    const fmi2Integer order[], fmi2Real value[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component instance, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentPoint);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component instance);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component instance, const fmi2StatusKind kind,
                                     fmi2Status *value);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component instance, const fmi2StatusKind kind,
                                         fmi2Real *value);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component instance, const fmi2StatusKind kind,
                                            fmi2Integer *value);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component instance, const fmi2StatusKind kind,
                                            fmi2Boolean *value);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component instance, const fmi2StatusKind kind,
                                           fmi2String *value);

#endif /* TURBOROTOR_FMI2_H */
