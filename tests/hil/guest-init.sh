#!/bin/busybox sh
# /init of the HIL guest (tests/hil/run-hil.sh builds the image): brings up a
# kernel vcan0, then runs the SocketCAN unit tests, handctl can-probe, a
# handctl run against handsim-pucks in which a puck goes silent, each between
# @@HIL-BEGIN/@@HIL-END markers on the console. The CAN logs and reports go
# as a base64 tar on the second serial port (ttyS1); the host checks them.
/bin/busybox --install -s /bin
# busybox sh runs its own applets before PATH: iproute2 ip is called by its
# full path.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mkdir -p /dev/pts /tmp /run /log
mount -t devpts devpts /dev/pts
# No tmpfs on /tmp: the initramfs root is already in RAM, and the build tree
# (with the models the binaries load by absolute path) may live under /tmp.
mount -t tmpfs tmpfs /run
# The kernel's chatter would interleave with the results on the console.
echo 1 > /proc/sys/kernel/printk

uptime_s() { cut -d' ' -f1 /proc/uptime; }
begin() { echo "@@HIL-BEGIN $1 at=$(uptime_s)"; }
end() { echo "@@HIL-END $1 rc=$2 at=$(uptime_s)"; }

begin modules
rc=0
for module in can can-raw can-dev vcan evdev; do
  insmod /lib/modules/$module.ko || rc=1
done
/usr/sbin/ip link add dev vcan0 type vcan || rc=1
/usr/sbin/ip link set up vcan0 || rc=1
/usr/sbin/ip -details link show vcan0
ls /dev/input/
end modules $rc

# The emulator at SCHED_FIFO 70, under handctl's RT loop (80) and above the
# planner threads: the firmware's reply deadlines (1 ms while enumerating,
# 10 ms while streaming) must not trip on guest scheduling (one vCPU).
emulator_realtime() {
  chrt -f -p 70 $emulator_pid > /dev/null
}
# Emulator started in the background; waits until it has printed its banner.
start_emulator() {  # name, emulator options
  emulator_out=/log/$1.emulator
  shift
  handsim-pucks "$@" > $emulator_out 2>&1 &
  emulator_pid=$!
  for i in $(seq 100); do
    grep -q 'pucks 11..14 on' $emulator_out && return 0
    sleep 0.1
  done
  return 1
}
stop_emulator() {
  kill -TERM $emulator_pid
  wait $emulator_pid
  cat $emulator_out
}
start_candump() {
  candump -L vcan0 > "$1" &
  candump_pid=$!
  sleep 0.2
}
stop_candump() {
  sleep 0.2  # the last frames reach candump's socket
  kill -TERM $candump_pid
  wait $candump_pid
}

begin socketcan-unit-tests
drivers_tests --gtest_filter='SocketCan*' --gtest_color=no
end socketcan-unit-tests $?

begin can-probe
start_candump /log/probe.can
start_emulator probe --can vcan0
emulator_realtime
handctl can-probe --can vcan0
rc=$?
stop_emulator
stop_candump
end can-probe $rc

run_handctl() {  # name, extra emulator options
  name=$1
  shift
  start_candump /log/$name.can
  start_emulator $name --can vcan0 --tracker-pty --tracker-link /run/tracker "$@"
  emulator_realtime
  handctl run --config /hil/hil.yaml --best-effort --duration-s $duration_s \
    --count-allocations --report /log/$name.json > /log/$name.out 2>&1 &
  handctl_pid=$!
}
finish_handctl() {
  wait $handctl_pid
  rc=$?
  cat /log/$1.out
  stop_emulator
  stop_candump
  cat /log/$1.json
  return $rc
}

# One run for both paths (loading the planner costs most of the guest's
# time): 3 s of normal streaming, then F1 stops answering and the firmware
# must stop the motors and latch the fault for the remaining 2 s.
begin run
duration_s=5
run_handctl run
for i in $(seq 1200); do
  grep -q 'armed at' /log/run.out && break
  kill -0 $handctl_pid 2> /dev/null || break
  sleep 0.1
done
sleep 3
kill -USR1 $emulator_pid
finish_handctl run
end run $?

begin archive
stty -F /dev/ttyS1 raw -echo
tar -czf - -C /log . | base64 > /dev/ttyS1
sync
end archive $?

echo "@@HIL-DONE"
poweroff -f
