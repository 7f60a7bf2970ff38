/* relay_sdk: the network and UART calls the ESP8266 relay
 * (relay_esp8266.c) needs from the vendor SDK, as a few plain functions.
 * The SDK is not packaged on Debian, so `make relay-esp8266` compiles the
 * relay against these declarations and leaves them undefined; a student
 * who builds the board writes them over Espressif's ESP8266_RTOS_SDK
 * (docs/hardware.md, "The ESP8266 relay", says which SDK call goes where)
 * and links the SDK. Strings are NUL-terminated unless a length is given.
 */
#ifndef RELAY_SDK_H
#define RELAY_SDK_H

#include <stdint.h>

/* Wi-Fi station on ssid / password, then the MQTT client to host:port with
 * user / password and client id; 0 if started (connection comes later:
 * relay_esp_connected()). */
int sdk_net_start(const char *ssid, const char *wifi_password, const char *host, uint16_t port,
                  const char *user, const char *password, const char *client_id);
/* Subscribe (QoS 0); 0 if sent. */
int sdk_mqtt_subscribe(const char *topic);
/* Publish len bytes (QoS 0, not retained); 0 if sent or queued. */
int sdk_mqtt_publish(const char *topic, const uint8_t *data, uint16_t len);
/* UART0 at baud 8N1 (to the AVR's RXD / TXD) */
int sdk_uart_init(uint32_t baud);
/* Up to cap bytes the UART has received, without waiting; the count. */
uint16_t sdk_uart_read(uint8_t *buf, uint16_t cap);
/* Queue len bytes for the UART; the count taken. */
uint16_t sdk_uart_write(const uint8_t *data, uint16_t len);
/* The motor-enable GPIO: an output, then its level. */
void sdk_gpio_output(uint8_t pin);
void sdk_gpio_set(uint8_t pin, uint8_t level);
/* Milliseconds since boot. */
uint32_t sdk_millis(void);
/* Sleep (lets the SDK's tasks run). */
void sdk_delay_ms(uint32_t ms);

/* What the SDK's MQTT event handler calls in the relay: */
void relay_esp_connected(uint8_t up);
void relay_esp_message(const char *topic, uint16_t topic_len, const uint8_t *data, uint32_t len);

#endif
