// Reads a run's event log with LCM's Java API (lcm.jar) and decodes every event with the Java
// classes lcm-gen -j made from lcmtypes/ (dock_lcmtypes.jar, the classes lcm-spy finds on its
// CLASSPATH). Each decoded message is encoded again and must give the event's bytes back.
//
// usage: java -cp lcm.jar:dock_lcmtypes.jar:DIR LogReader RUN.lcmlog
// Prints one line per channel ("channel NAME COUNT") in name order, then the RUN_RESULT's
// outcome, crossing and times; exit 1 with a message for an event that does not decode or
// round-trip, or a channel that is not the contract's.
import java.io.EOFException;
import java.io.IOException;
import java.util.Arrays;
import java.util.Map;
import java.util.TreeMap;

import lcm.lcm.LCMDataOutputStream;
import lcm.lcm.LCMEncodable;
import lcm.logging.Log;

public class LogReader {
    static LCMEncodable decode(String channel, byte[] data) throws IOException {
        switch (channel) {
            case "NAV_ESTIMATE": return new dock.nav_estimate_t(data);
            case "PLANT_TRUTH": return new dock.plant_truth_t(data);
            case "USBL_FIX": return new dock.usbl_fix_t(data);
            case "DVL": return new dock.dvl_t(data);
            case "AHRS_DEPTH": return new dock.ahrs_depth_t(data);
            case "GUIDANCE_REF": return new dock.guidance_ref_t(data);
            case "THRUSTER_CMD": return new dock.thruster_cmd_t(data);
            case "THRUSTERS": return new dock.thrusters_t(data);
            case "SECTION_CROSSING": return new dock.section_crossing_t(data);
            case "RUN_RESULT": return new dock.run_result_t(data);
            default: throw new IOException("channel " + channel + " is not one of the contract's");
        }
    }

    public static void main(String[] args) throws Exception {
        if (args.length != 1) {
            System.err.println("usage: LogReader RUN.lcmlog");
            System.exit(2);
        }
        Log log = new Log(args[0], "r");
        Map<String, Integer> counts = new TreeMap<>();
        dock.run_result_t result = null;
        long events = 0;
        while (true) {
            Log.Event ev;
            try {
                ev = log.readNext();
            } catch (EOFException end) {
                break;
            }
            LCMEncodable msg;
            try {
                msg = decode(ev.channel, ev.data);
            } catch (IOException e) {
                System.err.println("LogReader: event " + events + " on " + ev.channel + ": " + e.getMessage());
                System.exit(1);
                return;
            }
            LCMDataOutputStream out = new LCMDataOutputStream();
            msg.encode(out);
            if (!Arrays.equals(out.toByteArray(), ev.data)) {
                System.err.println("LogReader: event " + events + " on " + ev.channel + " does not encode back to its bytes");
                System.exit(1);
            }
            counts.merge(ev.channel, 1, Integer::sum);
            if (msg instanceof dock.run_result_t) result = (dock.run_result_t) msg;
            ++events;
        }
        log.close();
        for (Map.Entry<String, Integer> e : counts.entrySet()) {
            System.out.println("channel " + e.getKey() + " " + e.getValue());
        }
        if (result == null) {
            System.err.println("LogReader: no RUN_RESULT");
            System.exit(1);
        }
        // the doubles as their IEEE 754 bits (16 hex digits): exact
        System.out.println("run_result method=" + result.method + " outcome=" + result.outcome_name
                           + " mouth_crossed=" + result.mouth_crossed + " mouth_nose_y_m=" + bits(result.mouth_nose_y_m)
                           + " mouth_heading_rad=" + bits(result.mouth_heading_rad)
                           + " sim_time_s=" + bits(result.sim_time_s));
    }

    static String bits(double v) {
        return String.format("%016x", Double.doubleToRawLongBits(v));
    }
}
