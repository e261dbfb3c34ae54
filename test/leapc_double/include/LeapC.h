/* LeapC.h of the sign_hand LeapC test double (test/leapc_double/).
 *
 * Written for this project from the public Ultraleap SDK documentation; it is NOT the SDK's
 * header. It declares only the part of the real LeapC.h (Gemini, SDK 5.x) that
 * leap_motion_node/src/leapc_source.cpp uses, with the real header's names, types, enum values,
 * struct layouts (the real header packs every struct: #pragma pack(1)) and calling-convention
 * macros, so that the source compiles unchanged against either header. Where the real header
 * has more union members or enumerators than are used here, the ones declared keep the real
 * values and the union keeps its size (every member is one pointer).
 */
#ifndef _LEAP_C_H
#define _LEAP_C_H

#ifndef LEAP_EXPORT
#ifdef _MSC_VER
#define LEAP_EXPORT __declspec(dllimport)
#else
#define LEAP_EXPORT
#endif
#endif

#ifdef _MSC_VER
#define LEAP_CALL __stdcall
#else
#define LEAP_CALL
#endif

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#pragma pack(1)

#ifdef __cplusplus
extern "C" {
#endif

/* Result codes (all of SDK 5.x's, with their values). */
typedef enum _eLeapRS {
  eLeapRS_Success = 0x00000000,
  eLeapRS_UnknownError = 0xE2010000,
  eLeapRS_InvalidArgument = 0xE2010001,
  eLeapRS_InsufficientResources = 0xE2010002,
  eLeapRS_InsufficientBuffer = 0xE2010003,
  eLeapRS_Timeout = 0xE2010004,
  eLeapRS_NotConnected = 0xE2010005,
  eLeapRS_HandshakeIncomplete = 0xE2010006,
  eLeapRS_BufferSizeOverflow = 0xE2010007,
  eLeapRS_ProtocolError = 0xE2010008,
  eLeapRS_InvalidClientID = 0xE2010009,
  eLeapRS_UnexpectedClosed = 0xE201000A,
  eLeapRS_UnknownImageFrameRequest = 0xE201000B,
  eLeapRS_UnknownTrackingFrameID = 0xE201000C,
  eLeapRS_RoutineIsNotSeer = 0xE201000D,
  eLeapRS_TimestampTooEarly = 0xE201000E,
  eLeapRS_ConcurrentPoll = 0xE201000F,
  eLeapRS_NotAvailable = 0xE7010002,
  eLeapRS_NotStreaming = 0xE7010004,
  eLeapRS_CannotOpenDevice = 0xE7010005,
  eLeapRS_Unsupported = 0xE7010006,
} eLeapRS;

typedef enum _eLeapTrackingMode {
  eLeapTrackingMode_Desktop = 0,
  eLeapTrackingMode_HMD = 1,
  eLeapTrackingMode_ScreenTop = 2,
  eLeapTrackingMode_Unknown = 3
} eLeapTrackingMode;

#define LEAP_SUCCEEDED(rs) ((rs & 0x80000000) == 0)
#define LEAP_FAILED(rs) ((rs & 0x80000000) != 0)

typedef struct _LEAP_CONNECTION* LEAP_CONNECTION;
typedef struct _LEAP_DEVICE* LEAP_DEVICE;

typedef struct _LEAP_DEVICE_REF {
  void* handle;
  uint32_t id;
} LEAP_DEVICE_REF;

typedef enum _eLeapConnectionConfig {
  eLeapConnectionConfig_MultiDeviceAware = 0x00000001,
} eLeapConnectionConfig;

typedef enum _eLeapTrackingOrigin {
  eLeapTrackingOrigin_DeviceCenter = 0,
  eLeapTrackingOrigin_DevicePrimaryCamera = 1
} eLeapTrackingOrigin;

typedef struct _LEAP_CONNECTION_CONFIG {
  uint32_t size;
  uint32_t flags;
  const char* server_namespace;
  eLeapTrackingOrigin tracking_origin;
} LEAP_CONNECTION_CONFIG;

LEAP_EXPORT int64_t LEAP_CALL LeapGetNow(void);
LEAP_EXPORT eLeapRS LEAP_CALL LeapCreateConnection(const LEAP_CONNECTION_CONFIG* pConfig,
                                                   LEAP_CONNECTION* phConnection);
LEAP_EXPORT eLeapRS LEAP_CALL LeapOpenConnection(LEAP_CONNECTION hConnection);

typedef struct _LEAP_CONNECTION_EVENT {
  uint32_t flags;
} LEAP_CONNECTION_EVENT;

typedef struct _LEAP_CONNECTION_LOST_EVENT {
  uint32_t flags;
} LEAP_CONNECTION_LOST_EVENT;

typedef struct _LEAP_TRACKING_MODE_EVENT {
  uint32_t reserved;
  eLeapTrackingMode current_tracking_mode;
} LEAP_TRACKING_MODE_EVENT;

LEAP_EXPORT eLeapRS LEAP_CALL LeapSetTrackingMode(LEAP_CONNECTION hConnection,
                                                  eLeapTrackingMode mode);
LEAP_EXPORT eLeapRS LEAP_CALL LeapSetTrackingModeEx(LEAP_CONNECTION hConnection,
                                                    LEAP_DEVICE hDevice, eLeapTrackingMode mode);

LEAP_EXPORT eLeapRS LEAP_CALL LeapGetDeviceList(LEAP_CONNECTION hConnection,
                                                LEAP_DEVICE_REF* pArray, uint32_t* pnArray);
LEAP_EXPORT eLeapRS LEAP_CALL LeapOpenDevice(LEAP_DEVICE_REF rDevice, LEAP_DEVICE* phDevice);
LEAP_EXPORT eLeapRS LEAP_CALL LeapSubscribeEvents(LEAP_CONNECTION hConnection, LEAP_DEVICE hDevice);

typedef enum _eLeapDevicePID {
  eLeapDevicePID_Unknown = 0x0000,
  eLeapDevicePID_Peripheral = 0x0003,
  eLeapDevicePID_LMC2 = 0x1206,
  eLeapDevicePID_Invalid = 0xFFFFFFFF
} eLeapDevicePID;

typedef struct _LEAP_DEVICE_INFO {
  uint32_t size;
  uint32_t status;
  uint32_t caps;
  eLeapDevicePID pid;
  uint32_t baseline;
  uint32_t serial_length;
  char* serial;
  float h_fov;
  float v_fov;
  uint32_t range;
} LEAP_DEVICE_INFO;

LEAP_EXPORT eLeapRS LEAP_CALL LeapGetDeviceInfo(LEAP_DEVICE hDevice, LEAP_DEVICE_INFO* info);

typedef struct _LEAP_DEVICE_EVENT {
  uint32_t flags;
  LEAP_DEVICE_REF device;
  uint32_t status;
} LEAP_DEVICE_EVENT;

typedef enum _eLeapDeviceStatus {
  eLeapDeviceStatus_Streaming = 0x00000001,
  eLeapDeviceStatus_Paused = 0x00000002,
  eLeapDeviceStatus_Robust = 0x00000004,
  eLeapDeviceStatus_Smudged = 0x00000008,
  eLeapDeviceStatus_LowResource = 0x00000010,
  eLeapDeviceStatus_UnknownFailure = 0xE8010000,
  eLeapDeviceStatus_BadCalibration = 0xE8010001,
  eLeapDeviceStatus_BadFirmware = 0xE8010002,
  eLeapDeviceStatus_BadTransport = 0xE8010003,
  eLeapDeviceStatus_BadControl = 0xE8010004,
} eLeapDeviceStatus;

typedef struct _LEAP_FRAME_HEADER {
  void* reserved;
  int64_t frame_id;
  int64_t timestamp; /* microseconds, referenced against LeapGetNow() */
} LEAP_FRAME_HEADER;

typedef struct _LEAP_VECTOR {
  union {
    float v[3];
    struct {
      float x;
      float y;
      float z;
    };
  };
} LEAP_VECTOR;

typedef struct _LEAP_QUATERNION {
  union {
    float v[4];
    struct {
      float x;
      float y;
      float z;
      float w;
    };
  };
} LEAP_QUATERNION;

typedef struct _LEAP_BONE {
  LEAP_VECTOR prev_joint;
  LEAP_VECTOR next_joint;
  float width;
  LEAP_QUATERNION rotation;
} LEAP_BONE;

typedef struct _LEAP_DIGIT {
  int32_t finger_id;
  union {
    LEAP_BONE bones[4];
    struct {
      LEAP_BONE metacarpal;
      LEAP_BONE proximal;
      LEAP_BONE intermediate;
      LEAP_BONE distal;
    };
  };
  uint32_t is_extended;
} LEAP_DIGIT;

typedef struct _LEAP_PALM {
  LEAP_VECTOR position;
  LEAP_VECTOR stabilized_position;
  LEAP_VECTOR velocity;
  LEAP_VECTOR normal;
  float width;
  LEAP_VECTOR direction;
  LEAP_QUATERNION orientation;
} LEAP_PALM;

typedef enum _eLeapHandType { eLeapHandType_Left, eLeapHandType_Right } eLeapHandType;

typedef struct _LEAP_HAND {
  uint32_t id;
  uint32_t flags;
  eLeapHandType type;
  float confidence; /* the SDK documents it as not currently used (always 1.0) */
  uint64_t visible_time;
  float pinch_distance;
  float grab_angle;
  float pinch_strength;
  float grab_strength;
  LEAP_PALM palm;
  union {
    struct {
      LEAP_DIGIT thumb;
      LEAP_DIGIT index;
      LEAP_DIGIT middle;
      LEAP_DIGIT ring;
      LEAP_DIGIT pinky;
    };
    LEAP_DIGIT digits[5];
  };
  LEAP_BONE arm;
} LEAP_HAND;

typedef struct _LEAP_TRACKING_EVENT {
  LEAP_FRAME_HEADER info;
  int64_t tracking_frame_id;
  uint32_t nHands;
  LEAP_HAND* pHands;
  float framerate;
} LEAP_TRACKING_EVENT;

typedef enum _eLeapEventType {
  eLeapEventType_None = 0,
  eLeapEventType_Connection,
  eLeapEventType_ConnectionLost,
  eLeapEventType_Device,
  eLeapEventType_DeviceFailure,
  eLeapEventType_Policy,
  eLeapEventType_Tracking = 0x100,
  eLeapEventType_ImageRequestError,
  eLeapEventType_ImageComplete,
  eLeapEventType_LogEvent,
  eLeapEventType_DeviceLost,
  eLeapEventType_ConfigResponse,
  eLeapEventType_ConfigChange,
  eLeapEventType_DeviceStatusChange,
  eLeapEventType_DroppedFrame,
  eLeapEventType_Image,
  eLeapEventType_PointMappingChange,
  eLeapEventType_TrackingMode,
  eLeapEventType_LogEvents,
  eLeapEventType_HeadPose,
  eLeapEventType_Eyes,
  eLeapEventType_IMU,
  eLeapEventType_NewDeviceTransform
} eLeapEventType;

typedef struct _LEAP_CONNECTION_MESSAGE {
  uint32_t size;
  eLeapEventType type;
  union {
    const void* pointer;
    const LEAP_CONNECTION_EVENT* connection_event;
    const LEAP_CONNECTION_LOST_EVENT* connection_lost_event;
    const LEAP_DEVICE_EVENT* device_event;
    const LEAP_TRACKING_EVENT* tracking_event;
    const LEAP_TRACKING_MODE_EVENT* tracking_mode_event;
  };
  uint32_t device_id;
} LEAP_CONNECTION_MESSAGE;

LEAP_EXPORT eLeapRS LEAP_CALL LeapPollConnection(LEAP_CONNECTION hConnection, uint32_t timeout,
                                                 LEAP_CONNECTION_MESSAGE* evt);
LEAP_EXPORT void LEAP_CALL LeapCloseDevice(LEAP_DEVICE hDevice);
LEAP_EXPORT void LEAP_CALL LeapCloseConnection(LEAP_CONNECTION hConnection);
LEAP_EXPORT void LEAP_CALL LeapDestroyConnection(LEAP_CONNECTION hConnection);

#ifdef __cplusplus
}
#endif

#pragma pack()

#endif
