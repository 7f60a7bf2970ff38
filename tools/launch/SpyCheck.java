// SpyCheck: proves that lcm-spy will decode every message of a log.
// It looks each event's type fingerprint up in lcm.spy.LCMTypeDatabase (the
// class lcm-spy itself uses, scanning the class path) and decodes it.
//   java -cp build/ftb_types.jar:/usr/share/java/lcm.jar:build/java-tools SpyCheck LOG
// Prints "channel count type" lines; exits 1 if any event has no known type.
import java.io.DataInputStream;
import java.io.ByteArrayInputStream;
import java.util.TreeMap;
import lcm.logging.Log;
import lcm.spy.LCMTypeDatabase;

public class SpyCheck {
    public static void main(String[] args) throws Exception {
        LCMTypeDatabase db = new LCMTypeDatabase();
        Log log = new Log(args[0], "r");
        TreeMap<String, String> types = new TreeMap<>();
        TreeMap<String, Integer> counts = new TreeMap<>();
        int unknown = 0;
        while (true) {
            Log.Event ev;
            try { ev = log.readNext(); } catch (java.io.EOFException e) { break; }
            long fp = 0;
            for (int i = 0; i < 8 && i < ev.data.length; i++) fp = (fp << 8) | (ev.data[i] & 0xff);
            Class<?> cls = db.getClassByFingerprint(fp);
            counts.merge(ev.channel, 1, Integer::sum);
            if (cls == null) { unknown++; types.put(ev.channel, "UNKNOWN"); continue; }
            cls.getConstructor(java.io.DataInput.class)
               .newInstance(new DataInputStream(new ByteArrayInputStream(ev.data)));
            types.put(ev.channel, cls.getName());
        }
        for (String ch : counts.keySet())
            System.out.println(ch + " " + counts.get(ch) + " " + types.get(ch));
        System.exit(unknown == 0 ? 0 : 1);
    }
}
