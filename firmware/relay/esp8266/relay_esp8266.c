/* relay_esp8266: the relay's ESP8266 image: the portable core
 * (firmware/relay/relay.c) on the SDK's Wi-Fi, MQTT and UART (relay_sdk.h).
 * The robot's number, the topic root, the broker and the logins are built
 * in (mk/esp8266.mk: make relay-esp8266 ROBOT_ID= RELAY_ROOT= ...); the
 * motor-enable line is GPIO RELAY_MOTOR_GPIO (docs/hardware.md: to the
 * L293D's enables, beside the AVR's PWM). No heap, no stdio. */
#include <stdint.h>

#include "relay.h"
#include "relay_sdk.h"

#ifndef RELAY_ID
#define RELAY_ID 1
#endif
#ifndef RELAY_ROOT
#define RELAY_ROOT "ftb/lab"
#endif
#ifndef RELAY_BROKER
#define RELAY_BROKER "192.168.4.1"
#endif
#ifndef RELAY_PORT
#define RELAY_PORT 1883
#endif
#ifndef RELAY_USER
#define RELAY_USER "r01"
#endif
#ifndef RELAY_PASSWORD
#define RELAY_PASSWORD ""
#endif
#ifndef RELAY_SSID
#define RELAY_SSID "lab"
#endif
#ifndef RELAY_WIFI_PASSWORD
#define RELAY_WIFI_PASSWORD ""
#endif
#ifndef RELAY_MOTOR_GPIO
#define RELAY_MOTOR_GPIO 5    /* D1 on a NodeMCU / Wemos board */
#endif

static relay_t relay;

static int esp_publish(void *ctx, const char *topic, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    return sdk_mqtt_publish(topic, data, len);
}

static uint16_t esp_uart_write(void *ctx, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    return sdk_uart_write(data, len);
}

static void esp_motor(void *ctx, uint8_t on)
{
    (void)ctx;
    sdk_gpio_set(RELAY_MOTOR_GPIO, on);
}

static const relay_hal_t esp_hal = { esp_publish, esp_uart_write, esp_motor, 0 };

void relay_esp_connected(uint8_t up)
{
    char topic[RELAY_TOPIC_LEN];
    uint8_t i;
    if (up)
        for (i = 0; relay_sub_topic(&relay, i, topic); i++)
            (void)sdk_mqtt_subscribe(topic);
    relay_connected(&relay, up, sdk_millis());
}

/* the SDK gives the topic with a length, not NUL-terminated */
void relay_esp_message(const char *topic, uint16_t topic_len, const uint8_t *data, uint32_t len)
{
    char t[RELAY_TOPIC_LEN];
    uint16_t i;
    if (topic_len >= RELAY_TOPIC_LEN) {
        relay.n.bad_down++;
        return;
    }
    for (i = 0; i < topic_len; i++)
        t[i] = topic[i];
    t[topic_len] = 0;
    relay_message(&relay, t, data, len, sdk_millis());
}

/* the SDK's application entry (ESP8266_RTOS_SDK: app_main) */
void app_main(void)
{
    uint8_t buf[128];
    sdk_gpio_output(RELAY_MOTOR_GPIO);
    (void)relay_init(&relay, &esp_hal, RELAY_ID, RELAY_ROOT);   /* the motor line low */
    (void)sdk_uart_init(RELAY_UART_BAUD);
    (void)sdk_net_start(RELAY_SSID, RELAY_WIFI_PASSWORD, RELAY_BROKER, RELAY_PORT, RELAY_USER, RELAY_PASSWORD,
                        RELAY_USER);
    for (;;) {
        uint16_t n = sdk_uart_read(buf, sizeof buf);
        uint32_t now = sdk_millis();
        if (n)
            relay_uart_rx(&relay, buf, n, now);
        relay_poll(&relay, now);
        sdk_delay_ms(2);
    }
}
