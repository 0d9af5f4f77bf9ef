#!/usr/bin/env node
// Prints MAVLink frames written by node-mavlink (the mappings generated from the MAVLink XML), one per line:
// "NAME VERSION HEX". tests/data/mavlink/node-mavlink-2.3.0-vectors.txt is this program's output; the C++ codec's
// unit tests decode those bytes and must encode the same messages to the same bytes.
//   node tests/mavlink-peer/vectors.mjs > tests/data/mavlink/node-mavlink-2.3.0-vectors.txt
import { MavLinkProtocolV1, MavLinkProtocolV2, minimal, common } from 'node-mavlink';

const v2 = new MavLinkProtocolV2(1, 1);  // system 1, component 1: an autopilot
const v1 = new MavLinkProtocolV1(1, 1);
const lines = [
  '# MAVLink frames written by node-mavlink 2.3.0 (tests/mavlink-peer/vectors.mjs, which sets each field):',
  '# "NAME VERSION HEX" per line. Regenerate: node tests/mavlink-peer/vectors.mjs (after npm ci there).',
];
const emit = (name, protocol, message, seq) =>
  lines.push(`${name} ${protocol === v1 ? 1 : 2} ${protocol.serialize(message, seq).toString('hex')}`);

const heartbeat = new minimal.Heartbeat();
heartbeat.type = 2;        // MAV_TYPE_QUADROTOR
heartbeat.autopilot = 12;  // MAV_AUTOPILOT_PX4
heartbeat.baseMode = 81;
heartbeat.customMode = 65536;
heartbeat.systemStatus = 4;  // MAV_STATE_ACTIVE
heartbeat.mavlinkVersion = 3;
emit('HEARTBEAT', v2, heartbeat, 0);

const imu = new common.HighresImu();
imu.timeUsec = 1234567890123n;
imu.xacc = 0.125; imu.yacc = -0.25; imu.zacc = -9.80665;
imu.xgyro = 0.001; imu.ygyro = -0.002; imu.zgyro = 0.5;
imu.xmag = 0.2; imu.ymag = 0.0; imu.zmag = 0.4;
imu.absPressure = 1013.25; imu.diffPressure = 0; imu.pressureAlt = 12.5; imu.temperature = 31.5;
imu.fieldsUpdated = 0x003f;  // accelerometer and gyro axes
imu.id = 0;
emit('HIGHRES_IMU', v2, imu, 1);
emit('HIGHRES_IMU', v1, imu, 2);

const imu2 = new common.HighresImu();  // mostly zeros: the v2 payload's trailing zeros are cut
imu2.timeUsec = 5000000n;
imu2.zacc = -9.81;
imu2.fieldsUpdated = 0;
emit('HIGHRES_IMU', v2, imu2, 3);

const scaled = new common.ScaledImu();
scaled.timeBootMs = 42000;
scaled.xacc = 12; scaled.yacc = -7; scaled.zacc = -1000;  // mG
scaled.xgyro = 3; scaled.ygyro = -4; scaled.zgyro = 250;  // mrad/s
scaled.xmag = 100; scaled.ymag = 0; scaled.zmag = -300;
scaled.temperature = 2550;
emit('SCALED_IMU', v2, scaled, 4);

const raw = new common.RawImu();
raw.timeUsec = 42000123n;
raw.xacc = 100; raw.yacc = -200; raw.zacc = -4096;
raw.xgyro = 1; raw.ygyro = -2; raw.zgyro = 300;
raw.xmag = 0; raw.ymag = 0; raw.zmag = 0;
raw.id = 1; raw.temperature = 2400;
emit('RAW_IMU', v2, raw, 5);

const request = new common.TimeSync();  // a companion's request: tc1 = 0, ts1 = its clock
request.tc1 = 0n;
request.ts1 = 1798189176204741000n;
request.targetSystem = 1;
request.targetComponent = 1;
emit('TIMESYNC', v2, request, 6);
const reply = new common.TimeSync();  // the autopilot's answer: tc1 = its clock, ts1 echoed
reply.tc1 = 42000123456789n;
reply.ts1 = 1798189176204741000n;
reply.targetSystem = 0;
reply.targetComponent = 0;
emit('TIMESYNC', v2, reply, 7);

const time = new common.SystemTime();
time.timeUnixUsec = 1798189176204741n;
time.timeBootMs = 42000;
emit('SYSTEM_TIME', v2, time, 8);

process.stdout.write(lines.join('\n') + '\n');
