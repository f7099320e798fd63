#!/bin/busybox sh
# /init of the HIL guest (tests/hil/run-hil.sh builds the image): brings up a
# kernel vcan0, then runs the SocketCAN unit tests, handctl can-probe, and
# one handctl run against handsim-pucks with a scenario's scripted user (it
# approaches the object, waits for the pre-shape, presses close on a uinput
# button, lifts), after which a puck goes silent; each between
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
for module in can can-raw can-dev vcan evdev uinput; do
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
# Emulator started in the background; waits until it has printed its banner
# (with a scenario it loads the hand and object models first: seconds here).
start_emulator() {  # name, emulator options
  emulator_out=/log/$1.emulator
  shift
  handsim-pucks "$@" > $emulator_out 2>&1 &
  emulator_pid=$!
  for i in $(seq 600); do
    grep -q 'pucks 11..14 on' $emulator_out && return 0
    kill -0 $emulator_pid 2> /dev/null || break
    sleep 0.1
  done
  cat $emulator_out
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
  start_emulator $name --can vcan0 --tracker-pty --tracker-link /run/tracker "$@" &&
    echo "hil: emulator ready at=$(uptime_s)"
  emulator_realtime
  handctl run --config /hil/hil.yaml --best-effort --duration-s $duration_s \
    --count-allocations --report /log/$name.json --html /log/$name.html > /log/$name.out 2>&1 &
  handctl_pid=$!
}
finish_handctl() {
  wait $handctl_pid
  rc=$?
  cat /log/$1.out
  stop_emulator
  stop_candump
  cat /log/$1.json
  cat /log/$1.user.json
  return $rc
}
# CPU seconds (user + system) a process has used, from /proc/PID/stat.
cpu_s() {
  awk '{ printf "%.1f", ($14 + $15) / 100 }' /proc/$1/stat 2> /dev/null
}
# Waits for text in a file; every 10 s a progress line on the console, so a
# run that times out still shows how far it got.
wait_for() {  # file, text, tenths of a second at most
  for i in $(seq $3); do
    grep -q "$2" $1 && echo "hil: '$2' at=$(uptime_s)" && return 0
    kill -0 $handctl_pid 2> /dev/null || { echo "hil: handctl ended before '$2'"; return 1; }
    [ $((i % 100)) -eq 0 ] && echo "hil: waiting for '$2' at=$(uptime_s)" \
      "cpu handctl=$(cpu_s $handctl_pid) s emulator=$(cpu_s $emulator_pid) s;" \
      "$(tail -n 1 /log/$name.out)"
    sleep 0.1
  done
  echo "hil: no '$2' within $(($3 / 10)) s"
  return 1
}

# One run for the grasp and the fault (loading the planner costs most of the
# guest's time): the scripted user of /hil/grasp.yaml (handsim-pucks
# --scenario) approaches the mug once handctl is armed, waits for the
# pre-shape, presses close (KEY_C on its uinput button, handctl's evdev
# input) and lifts; a second later F1 stops answering and the firmware must
# stop the motors and latch the fault; SIGTERM ends handctl 2 s after that.
# duration_s only bounds a run that hangs.
begin run
duration_s=150
run_handctl run --scenario /hil/grasp.yaml --config /hil/hil.yaml \
  --controller-log /log/run.out --report /log/run.user.json --input-link /run/button
wait_for /log/run.out 'armed at' 600
wait_for $emulator_out 'user lifted' 600
sleep 1
kill -USR1 $emulator_pid
sleep 2
kill -TERM $handctl_pid
finish_handctl run
end run $?

begin archive
stty -F /dev/ttyS1 raw -echo
tar -czf - -C /log . | base64 > /dev/ttyS1
sync
end archive $?

echo "@@HIL-DONE"
poweroff -f
